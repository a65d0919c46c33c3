/*---------------------------------------------------------------------------*\
Description
    `type soil;` fixed soil particles on the dp lattice of a box or a polygon (blocks/Region.H), of a zone of
    constant/porousProperties (its porosity, partial density and drag law). Water may share its
    space (the pores), and so may a wall (a cut-off wall or sheet pile through the soil).

Usage
    dam   { type soil; box (0 0) (5 10); zone dam; }
    shell { type soil; polygon ((0 0) (20 0) (20 10) (0 0)); zone shell; }
\*---------------------------------------------------------------------------*/
#include "BlockType.H"

#include <memory>

namespace seep {

namespace {

class SoilBlock final : public BlockType
{
public:
    BlockMaterial material() const override { return BlockMaterial::soil; }

    void generate(const std::string& name, const Dictionary& b, BlockBuild& build) const override
    {
        b.checkKeywords({"type", "box", "polygon", "zone"});
        const double dp = build.dp;
        const Region region = readRegion(b, dp, build.domain);
        if (region.isBox()) requireMultiples(b, region.bounds, dp);
        warnIfUnresolved(b, name, "the soil", region, dp, build.support);
        build.soilBounds.push_back(region.bounds);
        const SoilZone* zone = &soilZone(b, build.settings);
        const long zi = long(zone - build.settings.zones.data());
        for (const Point2& x : region.lattice(dp))
            if (!build.drained(x))
                build.add({x[0], x[1], 0.0}, {0.0, 0.0, 0.0}, 0.0, zone->partialDensity, zone->partialDensity * dp * dp,
                          zone->porosity, Kind::soil, zi);
    }
};

} // namespace

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(BlockTypeTable, soil, [] { return std::make_unique<SoilBlock>(); })

} // namespace seep
