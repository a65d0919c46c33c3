// seepPotentialFoam: the steady state of free-surface seepage through a rectangular dam, on a grid,
// in seconds (the name after OpenFOAM's potentialFoam). Reads the case seepSphFoam runs and writes
// the free surface, exit point, discharge and head field to postProcessing/seepPotentialFoam/:
// the answer for a user who needs only the steady state, and the reference for the SPH run.
#include "Arguments.H"
#include "BaiocchiSolver.H"
#include "MappedFreeSurfaceSolver.H"
#include "SeepageCase.H"
#include "SteadyOutput.H"

#include <chrono>
#include <iostream>

using namespace seep;

namespace {

int run(const Arguments& args)
{
    const SeepageCase c = readSeepageCase(args.caseDir);
    const SeepageProblem& p = c.problem;
    std::cout << "Soil block of zone '" << c.zoneName << "' (" << c.lawName << " law, K = " << p.law.K
              << " m/s): L = " << p.L << " m, H1 = " << p.H1 << " m, H2 = " << p.H2 << " m\n"
              << "Method " << c.method << " on " << c.nx << " x " << c.ny << " cells\n\n";

    const auto t0 = std::chrono::steady_clock::now();
    const SteadySolution s = c.method == "Baiocchi" ? solveBaiocchi(p, c.nx, c.ny)
                                                    : solveMappedFreeSurface(p, c.nx, c.ny, c.iteration, &std::cout);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    std::cout << "\nDischarge " << s.discharge << " m2/s per unit width";
    if (p.law.linear())
        std::cout << " (Charny " << p.charnyDischarge() << ", " << 100.0 * (s.discharge / p.charnyDischarge() - 1.0)
                  << " %)";
    std::cout << "\nExit point " << s.exitHeight + c.y0 << " m (seepage face " << s.exitHeight - p.H2
              << " m above the tail water)\n"
              << "Solved in " << seconds << " s (" << s.iterations << " iterations on the finest grid)\n";
    const auto dir = args.caseDir / "postProcessing/seepPotentialFoam";
    writeSteadySolution(dir, c, s, c.rho0, c.g, seconds);
    std::cout << "Written " << dir.string() << "/{freeSurface.xy, seepage.dat, head.vti}\n\nEnd\n";
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    return runApplicationMain(argc, argv, "seepPotentialFoam",
                              "Solves the steady free-surface seepage through the case's soil block\n"
                              "(Darcy or Ergun law) on a grid and writes postProcessing/seepPotentialFoam/.",
                              run, "Nothing was written.");
}
