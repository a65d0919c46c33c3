#include "SteadyOutput.H"

#include "FieldFile.H"

#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataWriter.h>

#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace seep {

namespace {

void writeVti(const std::filesystem::path& file, const SeepageCase& c, const SteadySolution& s, double rho0, double g)
{
    vtkNew<vtkImageData> image;
    image->SetDimensions(s.nx + 1, s.ny + 1, 1);
    image->SetOrigin(c.x0, c.y0, 0.0);
    image->SetSpacing(s.hx, s.hy, 1.0);
    const long n = long(s.nx + 1) * (s.ny + 1);
    auto array = [&](const char* name, int components) {
        vtkNew<vtkDoubleArray> a;
        a->SetName(name);
        a->SetNumberOfComponents(components);
        a->SetNumberOfTuples(n);
        image->GetPointData()->AddArray(a);
        return a.GetPointer();
    };
    vtkDoubleArray* h = array("h", 1);
    vtkDoubleArray* psi = array("psi", 1);
    vtkDoubleArray* p = array("p", 1);
    vtkDoubleArray* U = array("U", 3);
    for (int j = 0; j <= s.ny; ++j)
        for (int i = 0; i <= s.nx; ++i)
        {
            const long k = s.node(i, j);
            h->SetValue(k, s.pressureHead[k] + s.y(j) + c.y0);
            psi->SetValue(k, s.pressureHead[k]);
            p->SetValue(k, rho0 * g * s.pressureHead[k]);
            U->SetTuple3(k, s.qx[k], s.qy[k], 0.0);
        }
    const auto tmp = temporaryPathFor(file);
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(image);
    writer->SetDataModeToAppended();
    if (writer->Write() != 1)
    {
        std::filesystem::remove(tmp);
        throw std::runtime_error("cannot write " + file.string());
    }
    std::filesystem::rename(tmp, file);
}

} // namespace

void writeSteadySolution(const std::filesystem::path& dir, const SeepageCase& c, const SteadySolution& s,
                         double rho0, double g, double seconds)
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

    writeVti(dir / "head.vti", c, s, rho0, g);
    writeFileAtomically(dir / "freeSurface.xy", surface.str());
    writeFileAtomically(dir / "seepage.dat", summary.str());
}

} // namespace seep
