/*---------------------------------------------------------------------------*\
Description
    `type drain;` a free-draining region (a toe drain, a filter blanket, a drainage gallery, a
    pumped excavation floor): a box or polygon (blocks/Region.H) that holds no particles. It takes
    its space from the soil and water blocks (their lattice points inside it are not filled), so
    a drain may be drawn over a dam. Water reaching it meets no soil and no water: it is at
    atmospheric pressure there, as at a seepage face. Its lattice points complete the soil's
    kernel sum beside it as walls do (System::drainX, soil/SoilCoupling.H), so that the soil's
    drag reaches the drain's face. Water that enters it leaves the domain
    after the step, counted as outflow (the log's totals, waterBalance) and as this drain's own
    discharge (flowRate).

    seepPotentialFoam takes the drain's boundary as a seepage condition: pressure head zero where
    water leaves the soil into it, no flow where it would not.

Usage
    toeDrain { type drain; polygon ((40 0) (48 0) (48 1) (40 1) (40 0)); }
\*---------------------------------------------------------------------------*/
#include "BlockType.H"
#include "System.H"

#include <memory>

namespace seep {

namespace {

class DrainCondition final : public BoundaryCondition<2>
{
public:
    DrainCondition(std::string name, Region region) : name_(std::move(name)), region_(std::move(region)) {}

    const std::string& name() const override { return name_; }
    double volumeThrough() const override { return drained_; }

    void exchange(System<2>& sys, std::vector<char>& remove) override
    {
        auto& f = sys.fluid;
        const Box2& box = region_.bounds;
        const double rho0 = sys.constants.eos.rho0;
        for (std::size_t i = 0; i < f.size(); ++i)
        {
            if (f.kind[i] != Kind::fluid || remove[i]) continue;
            const double x = f.x[i][0], y = f.x[i][1];
            if (x < box.lower[0] || x > box.upper[0] || y < box.lower[1] || y > box.upper[1]) continue;
            if (!region_.contains(x, y)) continue;
            remove[i] = 1;
            const double volume = f.mass[i] / rho0;
            drained_ += volume;
            sys.counters.volumeOut += volume;
            ++sys.counters.drained;
        }
    }

private:
    std::string name_;
    Region region_;
    double drained_ = 0.0;
};

class DrainBlock final : public BlockType
{
public:
    BlockMaterial material() const override { return BlockMaterial::drain; }

    void generate(const std::string& name, const Dictionary& b, BlockBuild& build) const override
    {
        b.checkKeywords({"type", "box", "polygon"});
        const Region region = readRegion(b, build.dp, build.domain);
        if (region.isBox()) requireMultiples(b, region.bounds, build.dp);
        (void)name;
    }

    std::shared_ptr<BoundaryCondition<2>> condition(const std::string& name, const Dictionary& b, double dp,
                                                    int) const override
    {
        return std::make_shared<DrainCondition>(name, readRegion(b, dp, std::nullopt));
    }

    void steady(const std::string& name, const Dictionary& b, SteadyBuild& build) const override
    {
        b.checkKeywords({"type", "box", "polygon"});
        const Region region = readRegion(b, build.dp, build.box);
        build.domain.drains.push_back({name, region.vertices()});
        build.solid.push_back(region);
    }
};

} // namespace

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(BlockTypeTable, drain, [] { return std::make_unique<DrainBlock>(); })

} // namespace seep
