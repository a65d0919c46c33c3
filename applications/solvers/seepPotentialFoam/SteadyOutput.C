#include "SteadyOutput.H"

#include "FieldFile.H"
#include "MeshSolutionFile.H"
#include "SteadySolutionFile.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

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
    std::filesystem::remove(dir / "head.vtu"); // the finite element method's solution, now stale
    writeFileAtomically(dir / "freeSurface.xy", surface.str());
    writeFileAtomically(dir / "seepage.dat", summary.str());
}

} // namespace seep

namespace seep {

namespace {

// flowNet.dat: h and the stream function on a grid over the mesh (nan where dry or outside the
// soil), rows separated by blank lines (gnuplot's grid format, for contours: etc/RunFunctions'
// plotFlowNet); boundary.xy: the mesh's boundary edges, each a pair of lines.
void writeFlowNet(const std::filesystem::path& dir, const FiniteElementSolution& s, double meshSize)
{
    Point2 lo = s.nodes.front(), hi = lo;
    for (const Point2& p : s.nodes)
        for (std::size_t d = 0; d < 2; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
    // about half an element a cell, at most 400 x 400
    const double cell = std::max({0.5 * meshSize, (hi[0] - lo[0]) / 400.0, (hi[1] - lo[1]) / 400.0});
    const int nx = int(std::ceil((hi[0] - lo[0]) / cell)), ny = int(std::ceil((hi[1] - lo[1]) / cell));
    std::ostringstream net;
    net << "# x y h streamFunction   (nan where dry, outside the soil or beside a sheet pile; a row of x for each "
           "y)\n"
        << std::setprecision(8);
    std::array<double, 3> w{};
    // a cell either side of a sheet pile is left out: the head jumps across it, and contours drawn
    // through the jump would cross the pile
    std::vector<std::array<Point2, 2>> piles;
    for (const SeepageBoundaryEdge& e : s.mesh.boundary)
        if (e.kind == BoundaryKind::SheetPile) piles.push_back({s.nodes[e.nodes[0]], s.nodes[e.nodes[1]]});
    const auto besidePile = [&](const Point2& p) {
        for (const auto& [a, b] : piles)
        {
            const double dx = b[0] - a[0], dy = b[1] - a[1];
            const double u = std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
            if (std::hypot(p[0] - a[0] - u * dx, p[1] - a[1] - u * dy) < cell) return true;
        }
        return false;
    };
    for (int j = 0; j <= ny; ++j)
    {
        const double y = std::min(hi[1], lo[1] + j * cell);
        for (int i = 0; i <= nx; ++i)
        {
            const Point2 p{std::min(hi[0], lo[0] + i * cell), y};
            const int t = s.locator.locate(s.nodes, s.triangles, p, w);
            double h = std::nan(""), psi = std::nan("");
            if (t >= 0 && !besidePile(p))
            {
                const auto& tri = s.triangles[std::size_t(t)];
                double ph = 0.0, hh = 0.0, ss = 0.0;
                for (int k = 0; k < 3; ++k)
                {
                    const auto n = std::size_t(tri[std::size_t(k)]);
                    ph += w[std::size_t(k)] * s.pressureHead[n];
                    hh += w[std::size_t(k)] * s.head[n];
                    ss += w[std::size_t(k)] * s.streamFunction[n];
                }
                if (ph >= 0.0) h = hh, psi = ss;
            }
            net << p[0] << ' ' << p[1] << ' ' << h << ' ' << psi << '\n';
        }
        net << '\n';
    }
    writeFileAtomically(dir / "flowNet.dat", net.str());

    // boundary edges: those of one triangle only
    std::map<std::pair<int, int>, int> edges;
    for (const auto& t : s.triangles)
        for (int k = 0; k < 3; ++k)
        {
            const int a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
            ++edges[{std::min(a, b), std::max(a, b)}];
        }
    std::ostringstream outline;
    outline << "# x y   (the boundary of the meshed soil, edge by edge)\n" << std::setprecision(10);
    for (const auto& [e, count] : edges)
        if (count == 1)
            outline << s.nodes[std::size_t(e.first)][0] << ' ' << s.nodes[std::size_t(e.first)][1] << '\n'
                    << s.nodes[std::size_t(e.second)][0] << ' ' << s.nodes[std::size_t(e.second)][1] << "\n\n";
    writeFileAtomically(dir / "boundary.xy", outline.str());
}

} // namespace

void writeFiniteElementSolution(const std::filesystem::path& dir, const SeepageCase& c, const FiniteElementSolution& s,
                                double seconds)
{
    std::filesystem::create_directories(dir);
    std::ostringstream surface;
    surface << "#  x  y   (the free surface, p = 0; each piece of it after a blank line)\n" << std::setprecision(10);
    for (std::size_t k = 0; k < s.freeSurface.size(); ++k)
    {
        if (k > 0) surface << '\n';
        for (const Point2& p : s.freeSurface[k]) surface << p[0] << ' ' << p[1] << '\n';
    }

    const SteadyDomain& d = c.domain;
    std::ostringstream summary;
    summary
        << std::setprecision(10)
        << "# seepPotentialFoam: steady free-surface seepage by linear finite elements on the case's cross-section\n"
        << "# flows per unit width in m2/s: inflow.<reservoir> net into the soil, outflow.<drain> out of it into the "
           "drain,\n# seepageFace out through the faces open to the air; discharge = the sum of the inflows\n"
        << "method           finiteElement\n"
        << "meshSize         " << d.meshSize << "\n"
        << "nodes            " << s.nodes.size() << "\n"
        << "triangles        " << s.triangles.size() << "\n"
        << "discharge        " << s.flows.inflow() << "\n";
    for (std::size_t r = 0; r < d.reservoirs.size(); ++r)
        summary << "inflow." << d.reservoirs[r].name << ' ' << s.flows.reservoirInflow[r] << "\n";
    for (std::size_t k = 0; k < d.drains.size(); ++k)
        summary << "outflow." << d.drains[k].name << ' ' << s.flows.drainOutflow[k] << "\n";
    summary << "seepageFace      " << s.flows.seepageFaceOutflow << "\n"
            << "imbalance        " << s.flows.imbalance << "   # inflows - outflows\n";
    for (const auto& [name, line] : c.sectionLines)
    {
        // a line of which no point lies in the soil passes nothing: most likely drawn in the wrong place
        bool inSoil = false;
        for (std::size_t k = 0; k + 1 < line.size() && !inSoil; ++k)
            for (int j = 0; j <= 100 && !inSoil; ++j)
            {
                const double t = j / 100.0;
                const Point2 p{line[k][0] + t * (line[k + 1][0] - line[k][0]),
                               line[k][1] + t * (line[k + 1][1] - line[k][1])};
                inSoil = std::isfinite(s.headAt(p));
            }
        if (!inSoil)
            std::cerr << "Warning: sections line '" << name
                      << "' of system/seepPotentialDict crosses no soil: its discharge is written as 0\n";
        summary << "section." << name << ' ' << s.discharge(line)
                << "   # through the line of system/seepPotentialDict\n";
    }
    Point2 exit{};
    if (exitPointOf(s, exit))
        summary << "exitPoint        " << exit[0] << ' ' << exit[1]
                << "   # where the free surface meets a seepage face\n";
    // exit gradients along the lines asked for: per boundary edge, and the largest with the
    // safety against heave there, the zone's critical gradient over it
    std::ostringstream exits;
    exits
        << "# exit gradient -dh/dn (n out of the soil) per boundary edge along each line of system/seepPotentialDict\n"
        << "# line  distance  x  y  exitGradient  criticalGradient\n"
        << std::setprecision(8);
    for (const auto& [name, line] : c.exitLines)
    {
        const std::vector<BoundaryGradient> edges = s.exitGradient(line);
        if (edges.empty())
        {
            std::cerr << "Warning: exitGradient line '" << name
                      << "' of system/seepPotentialDict lies on no boundary of the soil: nothing written for it\n";
            continue;
        }
        const BoundaryGradient* top = &edges.front();
        for (const BoundaryGradient& e : edges)
        {
            const double ic = d.zones[std::size_t(e.zone)].criticalGradient;
            exits << name << ' ' << e.distance << ' ' << 0.5 * (e.a[0] + e.b[0]) << ' ' << 0.5 * (e.a[1] + e.b[1])
                  << ' ' << e.normal << ' ' << ic << '\n';
            if (e.normal > top->normal) top = &e;
        }
        const SteadyZone& z = d.zones[std::size_t(top->zone)];
        summary << "exitGradient." << name << ' ' << top->normal << "   # the largest, at ("
                << 0.5 * (top->a[0] + top->b[0]) << ' ' << 0.5 * (top->a[1] + top->b[1]) << "), in soil block "
                << z.name << "\n"
                << "criticalGradient." << name << ' ' << z.criticalGradient
                << "   # (rho_s/rho_w - 1)(1 - n) of soil block " << z.name << "\n"
                << "heaveSafety." << name << ' ' << z.criticalGradient / top->normal
                << "   # critical gradient / exit gradient\n";
    }
    summary << "iterations       " << s.iterations << "\n"
            << "residual         " << s.residual << "\n"
            << "seconds          " << seconds << "\n";

    if (!c.exitLines.empty())
        writeFileAtomically(dir / "exitGradient.dat", exits.str());
    else
        std::filesystem::remove(dir / "exitGradient.dat");
    writeMeshSolutionFile(dir / "head.vtu", s, c.rho0, c.g);
    writeFlowNet(dir, s, d.meshSize);
    std::filesystem::remove(dir / "head.vti"); // a grid method's solution, now stale
    writeFileAtomically(dir / "freeSurface.xy", surface.str());
    writeFileAtomically(dir / "seepage.dat", summary.str());
}

} // namespace seep
