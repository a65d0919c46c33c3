/*---------------------------------------------------------------------------*\
Description
    `type inlet;` and `type outlet;` the buffer of a reservoir beyond a plane normal to x
    (boundaries/OpenBoundary.H has its rules, boundaries/OpenBoundaryCondition.H applies them
    during the run): `layers` rows of particles behind
    the plane, in hydrostatic state, from `base` up to the level (or a lid `top` below it: a closed
    conduit under pressure). The inlet's reservoir lies upstream of the plane, the outlet's
    downstream, along `direction` (+1 or -1).

Usage
    upstream   { type inlet;  plane -7; direction 1; level 10; base 0; }
    downstream { type outlet; plane 8;  direction 1; levelTable ((0 2) (60 1)); layers 4; }
\*---------------------------------------------------------------------------*/
#include "BlockType.H"
#include "OpenBoundaryCondition.H"

#include <algorithm>
#include <cmath>
#include <memory>

namespace seep {

namespace {

class OpenBoundaryBlock final : public BlockType
{
public:
    explicit OpenBoundaryBlock(Kind kind) : kind_(kind) {}

    BlockMaterial material() const override { return BlockMaterial::water; }

    std::optional<OpenBoundary> boundary(const std::string& name, const Dictionary& b, double dp,
                                         int support) const override
    {
        b.checkKeywords({"type", "plane", "direction", "level", "levelTable", "layers", "base", "top"});
        OpenBoundary o;
        o.name = name;
        o.kind = kind_;
        o.plane = b.get<double>("plane");
        o.direction = b.getOrDefault<double>("direction", 1.0);
        if (o.direction != 1.0 && o.direction != -1.0) b.fail("direction", "direction is +1 or -1 (along x)");
        o.base = b.getOrDefault<double>("base", 0.0);
        double highest;
        if (b.found("levelTable"))
        {
            if (b.found("level"))
                b.fail("level", "give either level (constant) or levelTable ((time level) ...), not both");
            for (const auto& row : b.getVectorList("levelTable", 2))
            {
                if (!o.levelTable.empty() && !(row[0] > o.levelTable.back().first))
                    b.fail("levelTable", "the times of levelTable must increase");
                if (!(row[1] > o.base)) b.fail("levelTable", "every level of levelTable must lie above base");
                o.levelTable.emplace_back(row[0], row[1]);
            }
            if (o.levelTable.empty()) b.fail("levelTable", "levelTable needs at least one (time level) pair");
            o.level = o.levelTable.front().second;
            highest = o.level;
            for (const auto& [t, l] : o.levelTable) highest = std::max(highest, l);
        }
        else
        {
            o.level = b.get<double>("level");
            if (!(o.level > o.base)) b.fail("level", "level must lie above base");
            highest = o.level;
        }
        o.top = b.getOrDefault<double>("top", highest);
        if (!(o.top > o.base)) b.fail("top", "top must lie above base");
        o.layers = b.getOrDefault<int>("layers", support);
        if (o.layers < support)
            b.fail("layers", "an open boundary needs at least " + std::to_string(support) +
                                 " layers to fill the kernel support (2 h)");
        o.dp = dp;
        return o;
    }

    std::shared_ptr<BoundaryCondition<2>> condition(const std::string& name, const Dictionary& b, double dp,
                                                    int support) const override
    {
        return std::make_shared<OpenBoundaryCondition<2>>(*boundary(name, b, dp, support));
    }

    // A reservoir at the level the run starts from (a levelTable's first), or at the table's
    // level at time build.levelsAt; for a transient solution its table, the faces it covers those
    // of its highest level.
    void steady(const std::string& name, const Dictionary& b, SteadyBuild& build) const override
    {
        OpenBoundary o = *boundary(name, b, build.dp, build.support);
        if (build.transient)
        {
            for (const auto& [t, level] : o.levelTable) o.level = std::max(o.level, level);
            build.domain.reservoirs.push_back({name, o.level, o.levelTable});
        }
        else
        {
            o.level = o.levelAt(build.levelsAt);
            build.domain.reservoirs.push_back({name, o.level});
        }
        build.reservoirs.push_back(o);
        build.reservoirDicts.push_back(&b);
    }

    void generate(const std::string& name, const Dictionary& b, BlockBuild& build) const override
    {
        const double dp = build.dp;
        const OpenBoundary o = *boundary(name, b, dp, build.support);
        build.open.push_back(o);
        build.openDicts.push_back(&b);
        if (std::lround((std::min(o.level, o.top) - o.base) / dp) < build.support)
            b.warn(o.levelTable.empty() ? "level" : "levelTable",
                   "the water column of " + name + " (level - base) is fewer than the " +
                       std::to_string(build.support) + " dp of the kernel support (2h): dp does not resolve it");
        // the rows that OpenBoundaryCondition::refill keeps full during the run
        for (int r = 0; r < o.rows(); ++r)
            for (int k = 0; k < o.layers; ++k)
            {
                const double y = o.rowHeight(r), x = o.xAt(-(double(k) + 0.5) * dp);
                double p, rho;
                hydrostatic(build.settings, o.level, y, p, rho);
                build.add({x, y, 0.0}, {0.0, 0.0, 0.0}, p, rho, build.waterMass(rho), 1.0, o.kind);
            }
    }

private:
    Kind kind_;
};

} // namespace

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(BlockTypeTable, inlet,
                                     [] { return std::make_unique<OpenBoundaryBlock>(Kind::inlet); })
SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(BlockTypeTable, outlet,
                                     [] { return std::make_unique<OpenBoundaryBlock>(Kind::outlet); })

} // namespace seep
