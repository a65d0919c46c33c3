/*---------------------------------------------------------------------------*\
Description
    `type wall;` fixed dummy particles (walls/WallPressure.H gives their pressure): either the box
    or polygon (blocks/Region.H) filled, or with `sides` the region is the space they enclose and
    `layers N` layers of dummy particles lie outside those sides: a box's sides by name (bottom
    left right top), a polygon's by the number of the edge as written (edge k from vertex k to
    vertex k + 1), or all; the layers wrap round a corner between two listed edges. A wall needs
    at least the kernel support (ceil(2h/dp) layers) so that the water beside it sees a full kernel
    (docs/model.md section 5).

Usage
    base   { type wall; box (-7 -0.75) (8 0); }
    tank   { type wall; box (0 0) (4 3); sides (bottom left right); layers 3; }
    sloped { type wall; polygon ((0 0) (10 0) (10 5) (0 0)); sides (0 1); layers 4; }
\*---------------------------------------------------------------------------*/
#include "BlockType.H"

#include <cmath>
#include <memory>
#include <set>
#include <vector>

namespace seep {

namespace {

class WallBlock final : public BlockType
{
public:
    BlockMaterial material() const override { return BlockMaterial::wall; }

    void generate(const std::string& name, const Dictionary& b, BlockBuild& build) const override
    {
        b.checkKeywords({"type", "box", "polygon", "sides", "layers"});
        const double dp = build.dp;
        const int support = build.support;
        const Region region = readRegion(b, dp, build.domain);
        const int layers = b.getOrDefault<int>("layers", support);
        if (layers < support)
            b.fail("layers", "a wall needs at least " + std::to_string(support) +
                                 " layers to fill the kernel support (2h) of the water beside it" +
                                 supportNote(build.settings));
        const auto addWall = [&](const Point2& x) {
            build.add({x[0], x[1], 0.0}, {0.0, 0.0, 0.0}, 0.0, build.settings.constants.eos.rho0, build.wallMass(), 0.0,
                      Kind::wall);
        };
        if (!b.found("sides"))
        {
            if (region.isBox()) requireMultiples(b, region.bounds, dp);
            warnIfUnresolved(b, name, "the wall (unless another wall block backs it)", region, dp, support);
            build.solidWalls.push_back(region.bounds);
            for (const Point2& x : region.lattice(dp)) addWall(x);
            return;
        }
        if (!region.isBox())
        {
            for (const Point2& x : layersOutsideEdges(region, readEdges(b, region.ring.size()), layers * dp, dp))
                addWall(x);
            return;
        }
        const Box2 box = region.bounds;
        const auto addBox = [&](const Box2& w) {
            for (double y : lattice(w.lower[1], w.upper[1], dp))
                for (double x : lattice(w.lower[0], w.upper[0], dp)) addWall({x, y});
        };
        const std::set<std::string> sides = readSides(b);
        const double t0 = layers * dp;
        const double x0 = box.lower[0] - (sides.count("left") ? t0 : 0.0);
        const double x1 = box.upper[0] + (sides.count("right") ? t0 : 0.0);
        if (sides.count("bottom")) addBox(Box2{{x0, box.lower[1] - t0}, {x1, box.lower[1]}});
        if (sides.count("top")) addBox(Box2{{x0, box.upper[1]}, {x1, box.upper[1] + t0}});
        if (sides.count("left")) addBox(Box2{{box.lower[0] - t0, box.lower[1]}, {box.lower[0], box.upper[1]}});
        if (sides.count("right")) addBox(Box2{{box.upper[0], box.lower[1]}, {box.upper[0] + t0, box.upper[1]}});
    }

    // An impervious solid: the filled region, or the layers outside its listed sides.
    void steady(const std::string&, const Dictionary& b, SteadyBuild& build) const override
    {
        b.checkKeywords({"type", "box", "polygon", "sides", "layers"});
        const Region region = readRegion(b, build.dp, build.box);
        std::vector<Region> solids;
        const double t = b.getOrDefault<int>("layers", build.support) * build.dp;
        if (!b.found("sides"))
            solids.push_back(region);
        else if (region.isBox())
        {
            const Box2& box = region.bounds;
            const std::set<std::string> sides = readSides(b);
            const double x0 = box.lower[0] - (sides.count("left") ? t : 0.0);
            const double x1 = box.upper[0] + (sides.count("right") ? t : 0.0);
            const auto add = [&](const Box2& w) {
                Region r;
                r.key = "box";
                r.bounds = w;
                solids.push_back(r);
            };
            if (sides.count("bottom")) add(Box2{{x0, box.lower[1] - t}, {x1, box.lower[1]}});
            if (sides.count("top")) add(Box2{{x0, box.upper[1]}, {x1, box.upper[1] + t}});
            if (sides.count("left")) add(Box2{{box.lower[0] - t, box.lower[1]}, {box.lower[0], box.upper[1]}});
            if (sides.count("right")) add(Box2{{box.upper[0], box.lower[1]}, {box.upper[0] + t, box.upper[1]}});
        }
        else
        {
            // a band outside each listed edge (the ring runs counterclockwise: outside is to the right)
            const std::vector<Point2>& ring = region.ring;
            const std::size_t n = ring.size();
            const std::vector<bool> written = readEdges(b, n);
            for (std::size_t w = 0; w < n; ++w)
            {
                if (!written[w]) continue;
                const std::size_t k = region.reversed ? (2 * n - 2 - w) % n : w;
                const Point2& a = ring[k];
                const Point2& c = ring[(k + 1) % n];
                const double len = std::hypot(c[0] - a[0], c[1] - a[1]);
                const double nx = (c[1] - a[1]) / len * t, ny = -(c[0] - a[0]) / len * t;
                solids.push_back(polygonRegion({a, {a[0] + nx, a[1] + ny}, {c[0] + nx, c[1] + ny}, c}));
            }
        }
        for (const Region& r : solids)
        {
            build.domain.walls.push_back(r.vertices());
            build.solid.push_back(r);
        }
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

    // A polygon's `sides (0 2 ...)`: the indices of its edges as written (edge k from vertex k to
    // vertex k + 1), or `sides (all)`.
    static std::vector<bool> readEdges(const Dictionary& b, std::size_t n)
    {
        std::vector<bool> edges(n, false);
        for (const Token& tok : b.entry("sides").tokens)
        {
            if (tok.type == Token::Type::punctuation) continue;
            if (tok.text == "all")
            {
                edges.assign(n, true);
                continue;
            }
            long k = -1;
            if (tok.type == Token::Type::number && tok.text.find_first_not_of("0123456789") == std::string::npos)
                k = std::stol(tok.text);
            if (k < 0 || k >= long(n))
                throw InputError(tok.where.file, tok.where.line,
                                 "keyword 'sides': a polygon's sides are its edges by number, 0 to " +
                                     std::to_string(n - 1) +
                                     " (edge k runs from vertex k to vertex k + 1), or all; "
                                     "found '" +
                                     tok.text + "'");
            edges[std::size_t(k)] = true;
        }
        return edges;
    }

    // Lattice points outside the polygon within `thickness` of a listed edge, across it: the
    // nearest point of the edge lies between its ends, or is a vertex between two listed edges
    // (where the layers wrap round the corner).
    static std::vector<Point2> layersOutsideEdges(const Region& region, const std::vector<bool>& written,
                                                  double thickness, double dp)
    {
        const std::vector<Point2>& ring = region.ring;
        const std::size_t n = ring.size();
        // the ring runs counterclockwise; the edges are numbered as written
        std::vector<bool> listed(n, false);
        for (std::size_t k = 0; k < n; ++k)
            if (written[k]) listed[region.reversed ? (2 * n - 2 - k) % n : k] = true;
        Box2 reach = region.bounds;
        for (int d = 0; d < 2; ++d) reach.lower[d] -= thickness, reach.upper[d] += thickness;
        const double tol = 1e-12 * thickness;
        std::vector<Point2> points;
        for (const Point2& x : globalLattice(reach, dp))
        {
            if (region.contains(x[0], x[1])) continue;
            double nearest = 2.0 * thickness;
            bool take = false;
            for (std::size_t k = 0; k < n; ++k)
            {
                double along;
                const double d = distanceToEdge(ring, k, x[0], x[1], along);
                const bool across = along >= 0.0 && along <= 1.0;
                const bool corner = (along < 0.0 && listed[(k + n - 1) % n]) || (along > 1.0 && listed[(k + 1) % n]);
                const bool mine = listed[k] && (across || corner);
                if (d < nearest - tol)
                    nearest = d, take = mine;
                else if (d <= nearest + tol)
                    take = take || mine;
            }
            if (take && nearest < thickness) points.push_back(x);
        }
        return points;
    }

    // The lattice (i + 1/2) dp from the origin over a box.
    static std::vector<Point2> globalLattice(const Box2& box, double dp)
    {
        std::vector<Point2> points;
        const long i0 = long(std::ceil(box.lower[0] / dp - 0.5)), i1 = long(std::floor(box.upper[0] / dp - 0.5));
        const long j0 = long(std::ceil(box.lower[1] / dp - 0.5)), j1 = long(std::floor(box.upper[1] / dp - 0.5));
        for (long j = j0; j <= j1; ++j)
            for (long i = i0; i <= i1; ++i) points.push_back({(double(i) + 0.5) * dp, (double(j) + 0.5) * dp});
        return points;
    }
};

} // namespace

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(BlockTypeTable, wall, [] { return std::make_unique<WallBlock>(); })

} // namespace seep
