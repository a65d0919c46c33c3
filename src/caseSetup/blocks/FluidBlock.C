/*---------------------------------------------------------------------------*\
Description
    `type fluid;` water on the dp lattice of a box or a polygon (blocks/Region.H), at rest in
    hydrostatic state below its free surface `level` (default the region's top) with an initial
    velocity U, or, with
    `surface seepPotentialFoam;`, the water of the steady seepage solution in the region: below
    its free surface, with its pore pressure and Darcy velocity (run seepPotentialFoam first; the
    finite element solution head.vtu fills any region over the soil, a grid method's head.vti a
    box over its rectangular block).

Usage
    reservoir { type fluid; box (-7 0) (0 10); level 10; U (0 0); }
    pond      { type fluid; polygon ((-20 0) (0 0) (20 10) (-20 10) (-20 0)); level 10; }
    dam       { type fluid; box (0 0) (5 10); surface seepPotentialFoam; }
\*---------------------------------------------------------------------------*/
#include "BlockType.H"
#include "MeshSolutionFile.H"
#include "SteadySolutionFile.H"

#include <memory>
#include <sstream>

namespace seep {

namespace {

// The level of a fluid block is its free surface: the particles above it would start without pressure.
void checkFluidLevel(const Dictionary& b, const Region& region, double level, double dp)
{
    const Box2& box = region.bounds;
    const std::string& shape = region.key; // box or polygon
    if (level < box.upper[1] - 0.5 * dp)
    {
        std::ostringstream m;
        m << "level " << level << " lies " << (level < box.lower[1] ? "below the bottom" : "inside") << " of the "
          << shape << " (y from " << box.lower[1] << " to " << box.upper[1]
          << "): the water above it would hang without pressure; the level is the free surface, at or above the "
          << shape << "'s top (lower the " << shape << "'s top to the level)";
        b.fail("level", m.str());
    }
}

// `surface seepPotentialFoam;` and nothing that the steady solution sets itself.
void checkSteadyEntries(const Dictionary& b)
{
    b.getWord("surface", {"seepPotentialFoam"});
    if (b.found("level") || b.found("U"))
        b.fail(b.found("level") ? "level" : "U",
               "a block filled from the steady seepage solution (surface seepPotentialFoam) takes its level and U "
               "from it: remove this entry");
}

// The water of the steady seepage solution that seepPotentialFoam wrote
// (postProcessing/seepPotentialFoam/head.vti), on the lattice of the box below the steady free
// surface, with its pore pressure and Darcy velocity.
void addSteadySeepageWater(const Dictionary& b, const Box2& box, BlockBuild& build)
{
    checkSteadyEntries(b);
    const auto file = build.caseDir / "postProcessing/seepPotentialFoam/head.vti";
    SteadySolutionFile f;
    try
    {
        f = readSteadySolutionFile(file);
    }
    catch (const std::runtime_error& e)
    {
        b.fail("surface", e.what());
    }
    const SteadySolution& s = f.solution;
    const double L = s.nx * s.hx, tol = 1e-9 * std::max(1.0, L);
    if (box.lower[0] < f.x0 - tol || box.upper[0] > f.x0 + L + tol || box.lower[1] < f.y0 - tol)
        b.fail("box", "the box must lie within the soil block that seepPotentialFoam solved (x from " +
                          std::to_string(f.x0) + " to " + std::to_string(f.x0 + L) +
                          ", above y = " + std::to_string(f.y0) + ")");
    const auto& eos = build.settings.constants.eos;
    const double g = build.settings.g.norm();
    const double dp = build.dp;
    for (double y : lattice(box.lower[1], box.upper[1], dp))
        for (double x : lattice(box.lower[0], box.upper[0], dp))
        {
            const double xl = x - f.x0, yl = y - f.y0;
            if (yl > s.surfaceAt(xl)) continue;
            const double p = eos.rho0 * g * s.pressureHeadAt(xl, yl);
            const double rho = eos.density(p);
            build.add({x, y, 0.0}, {s.qxAt(xl, yl), s.qyAt(xl, yl), 0.0}, p, rho, build.waterMass(rho), 1.0,
                      Kind::fluid);
        }
}

// The same from the finite element solution (postProcessing/seepPotentialFoam/head.vtu): the
// lattice points of the region inside the meshed soil where the steady pressure head is positive.
void addMeshSeepageWater(const Dictionary& b, const Region& region, BlockBuild& build)
{
    checkSteadyEntries(b);
    MeshSolution s;
    try
    {
        s = readMeshSolutionFile(build.caseDir / "postProcessing/seepPotentialFoam/head.vtu");
    }
    catch (const std::runtime_error& e)
    {
        b.fail("surface", e.what());
    }
    const auto& eos = build.settings.constants.eos;
    const double g = build.settings.g.norm(), dp = build.dp;
    long filled = 0;
    for (const Point2& x : region.lattice(dp))
    {
        if (build.drained(x)) continue;
        const double psi = s.pressureHeadAt(x);
        if (!(psi > 0.0)) continue; // dry, or outside the soil
        const double p = eos.rho0 * g * psi;
        const Point2 q = s.velocityAt(x);
        const double rho = eos.density(p);
        build.add({x[0], x[1], 0.0}, {q[0], q[1], 0.0}, p, rho, build.waterMass(rho), 1.0, Kind::fluid);
        ++filled;
    }
    if (filled == 0)
        b.fail(region.key, "no point of the block lies in the wet soil of the steady solution "
                           "(postProcessing/seepPotentialFoam/head.vtu): draw it over the soil below the free surface");
}

class FluidBlock final : public BlockType
{
public:
    BlockMaterial material() const override { return BlockMaterial::water; }

    void generate(const std::string& name, const Dictionary& b, BlockBuild& build) const override
    {
        b.checkKeywords({"type", "box", "polygon", "level", "U", "surface"});
        const double dp = build.dp;
        const Region region = readRegion(b, dp, build.domain);
        if (region.isBox()) requireMultiples(b, region.bounds, dp);
        warnIfUnresolved(b, name, "its water", region, dp, build.support);
        if (b.found("surface"))
        {
            if (std::filesystem::exists(build.caseDir / "postProcessing/seepPotentialFoam/head.vtu"))
            {
                addMeshSeepageWater(b, region, build);
                return;
            }
            if (!region.isBox())
                b.fail("surface", "a polygon filled from the steady seepage solution (surface seepPotentialFoam) "
                                  "needs seepPotentialFoam's finiteElement method (head.vtu); the grid methods' "
                                  "head.vti takes a box over the soil block they solved");
            addSteadySeepageWater(b, region.bounds, build);
            return;
        }
        const double level = b.getOrDefault<double>("level", region.bounds.upper[1]);
        checkFluidLevel(b, region, level, dp);
        std::vector<double> u0{0.0, 0.0};
        if (b.found("U")) u0 = b.getNumbers("U", 2);
        for (const Point2& x : region.lattice(dp))
        {
            if (build.drained(x)) continue;
            double p, rho;
            hydrostatic(build.settings, level, x[1], p, rho);
            build.add({x[0], x[1], 0.0}, {u0[0], u0[1], 0.0}, p, rho, build.waterMass(rho), 1.0, Kind::fluid);
        }
    }
};

} // namespace

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(BlockTypeTable, fluid, [] { return std::make_unique<FluidBlock>(); })

} // namespace seep
