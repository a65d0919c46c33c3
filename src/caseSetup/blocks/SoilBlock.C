/*---------------------------------------------------------------------------*\
Description
    `type soil;` fixed soil particles on the dp lattice of a box, of a zone of
    constant/porousProperties (its porosity, partial density and drag law). Water may share its
    space (the pores), and so may a wall (a cut-off wall or sheet pile through the soil).

Usage
    dam { type soil; box (0 0) (5 10); zone dam; }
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
        b.checkKeywords({"type", "box", "zone"});
        const double dp = build.dp;
        const Box2 box = readBox(b);
        requireMultiples(b, box, dp);
        warnIfUnresolved(b, name, "the soil", thinnest(box), dp, build.support);
        build.soilBoxes.push_back(box);
        const SoilZone* zone = &soilZone(b, build.settings);
        const long zi = long(zone - build.settings.zones.data());
        for (double y : lattice(box.lower[1], box.upper[1], dp))
            for (double x : lattice(box.lower[0], box.upper[0], dp))
                build.add({x, y, 0.0}, {0.0, 0.0, 0.0}, 0.0, zone->partialDensity, zone->partialDensity * dp * dp,
                          zone->porosity, Kind::soil, zi);
    }
};

} // namespace

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(BlockTypeTable, soil, [] { return std::make_unique<SoilBlock>(); })

} // namespace seep
