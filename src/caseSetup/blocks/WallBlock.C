/*---------------------------------------------------------------------------*\
Description
    `type wall;` fixed dummy particles (walls/WallPressure.H gives their pressure): either the box
    filled, or with `sides (bottom left right top)` the box is the space they enclose and `layers N`
    layers of dummy particles lie outside those sides. A wall needs at least the kernel support
    (ceil(2h/dp) layers) so that the water beside it sees a full kernel (docs/model.md section 5).

Usage
    base { type wall; box (-7 -0.75) (8 0); }
    tank { type wall; box (0 0) (4 3); sides (bottom left right); layers 3; }
\*---------------------------------------------------------------------------*/
#include "BlockType.H"

#include <memory>
#include <set>

namespace seep {

namespace {

class WallBlock final : public BlockType
{
public:
    BlockMaterial material() const override { return BlockMaterial::wall; }

    void generate(const std::string& name, const Dictionary& b, BlockBuild& build) const override
    {
        b.checkKeywords({"type", "box", "sides", "layers"});
        const double dp = build.dp;
        const int support = build.support;
        Box2 box = readBox(b);
        const int layers = b.getOrDefault<int>("layers", support);
        if (layers < support)
            b.fail("layers", "a wall needs at least " + std::to_string(support) +
                                 " layers to fill the kernel support (2h) of the water beside it");
        const auto addWall = [&](const Box2& w) {
            for (double y : lattice(w.lower[1], w.upper[1], dp))
                for (double x : lattice(w.lower[0], w.upper[0], dp))
                    build.add({x, y, 0.0}, {0.0, 0.0, 0.0}, 0.0, build.settings.constants.eos.rho0, build.waterMass(),
                              0.0, Kind::wall);
        };
        if (!b.found("sides"))
        {
            requireMultiples(b, box, dp);
            warnIfUnresolved(b, name, "the wall (unless another wall block backs it)", thinnest(box), dp, support);
            build.solidWalls.push_back(box);
            addWall(box);
            return;
        }
        const std::set<std::string> sides = readSides(b);
        const double t0 = layers * dp;
        const double x0 = box.lower[0] - (sides.count("left") ? t0 : 0.0);
        const double x1 = box.upper[0] + (sides.count("right") ? t0 : 0.0);
        if (sides.count("bottom")) addWall(Box2{{x0, box.lower[1] - t0}, {x1, box.lower[1]}});
        if (sides.count("top")) addWall(Box2{{x0, box.upper[1]}, {x1, box.upper[1] + t0}});
        if (sides.count("left")) addWall(Box2{{box.lower[0] - t0, box.lower[1]}, {box.lower[0], box.upper[1]}});
        if (sides.count("right")) addWall(Box2{{box.upper[0], box.lower[1]}, {box.upper[0] + t0, box.upper[1]}});
    }

private:
    static std::set<std::string> readSides(const Dictionary& b)
    {
        std::set<std::string> sides;
        for (const Token& tok : b.entry("sides").tokens)
        {
            if (tok.type == Token::Type::punctuation) continue;
            const std::set<std::string> valid{"bottom", "top", "left", "right"};
            if (!valid.count(tok.text))
            {
                const std::string near = nearestWord(tok.text, valid);
                throw InputError(tok.where.file, tok.where.line,
                                 "keyword 'sides': unknown side '" + tok.text + "' (bottom, top, left, right)" +
                                     (near.empty() ? std::string() : "; did you mean '" + near + "'?"));
            }
            sides.insert(tok.text);
        }
        return sides;
    }
};

} // namespace

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(BlockTypeTable, wall, [] { return std::make_unique<WallBlock>(); })

} // namespace seep
