#include "SteadyOutput.H"

#include "FieldFile.H"
#include "SteadySolutionFile.H"

#include <iomanip>
#include <sstream>

namespace seep {

void writeSteadySolution(const std::filesystem::path& dir, const SeepageCase& c, const SteadySolution& s, double rho0,
                         double g, double seconds)
{
    std::filesystem::create_directories(dir);
    std::ostringstream surface;
    surface << "#  x  y\n" << std::setprecision(10);
    for (std::size_t k = 0; k < s.surfaceX.size(); ++k)
        surface << s.surfaceX[k] + c.x0 << ' ' << s.surfaceY[k] + c.y0 << '\n';

    const SeepageProblem& p = c.problem;
    std::ostringstream summary;
    summary << std::setprecision(10) << "# seepPotentialFoam: steady free-surface seepage through soil block zone '"
            << c.zoneName << "' (" << c.lawName << " law)\n"
            << "# lengths in m, discharge per unit width in m2/s, heights above the block's base at y = " << c.y0
            << "\n"
            << "method           " << s.method << "\n"
            << "cells            " << s.nx << ' ' << s.ny << "\n"
            << "L                " << p.L << "\nH1               " << p.H1 << "\nH2               " << p.H2
            << "\nK                " << p.law.K << "\nb                " << p.law.b << "\n"
            << "discharge        " << s.discharge << "\n"
            << "dischargeSpread  " << s.dischargeSpread << "   # (max - min)/mean over the grid's sections\n";
    if (p.law.linear()) summary << "charnyDischarge  " << p.charnyDischarge() << "\n";
    summary << "exitHeight       " << s.exitHeight << "\n"
            << "seepageFace      " << s.exitHeight - p.H2 << "   # exit point above the tail water\n"
            << "iterations       " << s.iterations << "\n"
            << "seconds          " << seconds << "\n";

    writeSteadySolutionFile(dir / "head.vti", s, c.x0, c.y0, rho0, g);
    writeFileAtomically(dir / "freeSurface.xy", surface.str());
    writeFileAtomically(dir / "seepage.dat", summary.str());
}

} // namespace seep
