// seepPotentialFoam: the steady state of free-surface seepage through the case's cross-section, in
// seconds (the name after OpenFOAM's potentialFoam): by finite elements for any case, or on a grid
// for one rectangular dam. Reads the case seepSphFoam runs and writes the free surface, the flows,
// exit point and head field to postProcessing/seepPotentialFoam/: the answer for a user who needs
// only the steady state, and the reference for the SPH run.
#include "Arguments.H"
#include "BaiocchiSolver.H"
#include "MappedFreeSurfaceSolver.H"
#include "SeepageCase.H"
#include "SteadyOutput.H"

#include <chrono>
#include <iostream>

using namespace seep;

namespace {

// Any cross-section: finite elements (FiniteElementSeepage.H).
int runFiniteElement(const Arguments& args, SeepageCase& c)
{
    const SteadyDomain& d = c.domain;
    std::cout << "Cross-section of " << d.zones.size() << " soil zone(s), " << d.walls.size() << " wall(s), "
              << d.drains.size() << " drain(s), " << d.reservoirs.size() << " reservoir(s)\n";
    for (const SteadyZone& z : d.zones)
        std::cout << "  zone " << z.name << ": K = " << z.Kmajor << " m/s" << (z.b > 0.0 ? " (Forchheimer b = " : "")
                  << (z.b > 0.0 ? std::to_string(z.b) + " s2/m2)" : "") << "\n";
    for (const SteadyReservoir& r : d.reservoirs)
        std::cout << "  reservoir " << r.name << ": level " << r.level << " m\n";
    std::cout << "Method finiteElement, elements of " << d.meshSize << " m\n\n";
    c.control.log = &std::cout;
    const auto t0 = std::chrono::steady_clock::now();
    const FiniteElementSolution s = solveFiniteElementSeepage(d, c.control);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "\nMesh: " << s.nodes.size() << " nodes, " << s.triangles.size() << " triangles\n"
              << "Discharge " << s.flows.inflow() << " m2/s per unit width\n";
    for (std::size_t r = 0; r < d.reservoirs.size(); ++r)
        std::cout << "  into the soil from " << d.reservoirs[r].name << ": " << s.flows.reservoirInflow[r] << "\n";
    for (std::size_t k = 0; k < d.drains.size(); ++k)
        std::cout << "  into drain " << d.drains[k].name << ": " << s.flows.drainOutflow[k] << "\n";
    std::cout << "  out of the seepage faces: " << s.flows.seepageFaceOutflow << "\n"
              << "  imbalance " << s.flows.imbalance << "\n"
              << "Solved in " << seconds << " s (" << s.iterations << " iterations)\n";
    const auto dir = args.caseDir / "postProcessing/seepPotentialFoam";
    writeFiniteElementSolution(dir, c, s, seconds);
    std::cout << "Written " << dir.string() << "/{freeSurface.xy, seepage.dat, head.vtu, flowNet.dat, boundary.xy"
              << (c.exitLines.empty() ? "" : ", exitGradient.dat") << "}\n\nEnd\n";
    return 0;
}

int run(const Arguments& args)
{
    SeepageCase c = readSeepageCase(args.caseDir);
    if (c.finiteElement()) return runFiniteElement(args, c);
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
                              "Solves the steady free-surface seepage through the case's soil (Darcy or\n"
                              "Ergun law) and writes postProcessing/seepPotentialFoam/.",
                              run, "Nothing was written.");
}
