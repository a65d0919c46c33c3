/*---------------------------------------------------------------------------*\
Description
    `type sheetPile;` an impervious wall thinner than the kernel support, down to a line: a sheet
    pile, a cut-off wall of a few centimetres, a thin partition. Given as a line of one or more
    straight segments, `line ((x0 y0) (x1 y1) ...)`; it may end inside the soil (its tip, round
    which the water flows), on a wall or above the water. It takes no space and holds no particles
    of the time directories: the solver puts its dummy particles on each side and cuts sight
    through it (walls/ThinWalls.H), so that no water crosses it and no pressure leaks through it.
    seepPotentialFoam takes it as a no-flow line with the head free to jump across it.

    The particles lie at (i + 1/2) dp; a line through one of them would leave it on neither
    side, and is refused: lines along x = i dp or y = j dp lie halfway between two rows.

Usage
    pile { type sheetPile; line ((10 8) (10 2)); }          // driven from above the water to y = 2
    bent { type sheetPile; line ((4 6) (4 3) (6 3)); }      // two segments
\*---------------------------------------------------------------------------*/
#include "BlockType.H"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

namespace seep {

namespace {

std::string shown(const Point2& p)
{
    std::ostringstream s;
    s << '(' << p[0] << ' ' << p[1] << ')';
    return s.str();
}

// The nearest lattice point ((i + 1/2) dp, (j + 1/2) dp) to segment a-b, and its distance.
double nearestLatticePoint(const Point2& a, const Point2& b, double dp, Point2& nearest)
{
    const double x0 = std::min(a[0], b[0]), x1 = std::max(a[0], b[0]);
    const double y0 = std::min(a[1], b[1]), y1 = std::max(a[1], b[1]);
    const double ex = b[0] - a[0], ey = b[1] - a[1], L2 = ex * ex + ey * ey;
    double best = 1e300;
    for (long i = long(std::floor(x0 / dp - 0.5)) - 1; i <= long(std::ceil(x1 / dp - 0.5)) + 1; ++i)
        for (long j = long(std::floor(y0 / dp - 0.5)) - 1; j <= long(std::ceil(y1 / dp - 0.5)) + 1; ++j)
        {
            const double x = (double(i) + 0.5) * dp, y = (double(j) + 0.5) * dp;
            const double u = std::clamp(((x - a[0]) * ex + (y - a[1]) * ey) / L2, 0.0, 1.0);
            const double d = std::hypot(x - a[0] - u * ex, y - a[1] - u * ey);
            if (d < best)
            {
                best = d;
                nearest = {x, y};
            }
        }
    return best;
}

class SheetPileBlock final : public BlockType
{
public:
    BlockMaterial material() const override { return BlockMaterial::thinWall; }

    void generate(const std::string&, const Dictionary& b, BlockBuild& build) const override
    {
        b.checkKeywords({"type", "line"});
        // the checks (the solver makes its dummies); a pile holds water back as a wall does
        for (const auto& s : thinWalls(b, build.dp, build.domain))
            build.solidWalls.push_back(Box2{{std::min(s[0][0], s[1][0]), std::min(s[0][1], s[1][1])},
                                            {std::max(s[0][0], s[1][0]), std::max(s[0][1], s[1][1])}});
    }

    std::vector<ThinWallSegment> thinWalls(const Dictionary& b, double dp,
                                           const std::optional<Box2>& domain) const override
    {
        const std::string form = "line takes the pile's points in order, two or more: line ((x0 y0) (x1 y1))";
        if (!b.found("line")) b.fail("type", "a sheetPile block needs its line: " + form);
        const std::string usage = form + "; " + b.foundText("line");
        const std::vector<Vertex> v = readPoints(b, "line", usage);
        const std::string file = b.entry("line").where.file;
        const auto failAt = [&](const Vertex& at, const std::string& message) {
            throw InputError(file, at.line, "keyword 'line': " + message);
        };
        if (v.size() < 2) b.fail("line", "a sheet pile needs two points or more; " + usage);
        std::vector<ThinWallSegment> segments;
        for (std::size_t k = 0; k < v.size(); ++k)
        {
            if (domain && (v[k].x[0] < domain->lower[0] || v[k].x[0] > domain->upper[0] ||
                           v[k].x[1] < domain->lower[1] || v[k].x[1] > domain->upper[1]))
                failAt(v[k], "point " + std::to_string(k) + ' ' + shown(v[k].x) + " lies outside the domain " +
                                 shown(domain->lower) + " to " + shown(domain->upper));
            if (k == 0) continue;
            const Point2 &a = v[k - 1].x, &c = v[k].x;
            const double L = std::hypot(c[0] - a[0], c[1] - a[1]);
            if (L < dp)
                failAt(v[k], "the segment from point " + std::to_string(k - 1) + ' ' + shown(a) + " to point " +
                                 std::to_string(k) + ' ' + shown(c) + " is shorter than dp = " + std::to_string(dp) +
                                 " (a pile is resolved on the particle spacing)");
            Point2 hit{};
            if (nearestLatticePoint(a, c, dp, hit) < 1e-6 * dp)
                failAt(v[k], "the segment from point " + std::to_string(k - 1) + ' ' + shown(a) + " to point " +
                                 std::to_string(k) + ' ' + shown(c) + " runs through the particle position " +
                                 shown(hit) +
                                 " (particles lie at (i + 1/2) dp): move it off the lattice, e.g. onto x = i dp "
                                 "or y = j dp, halfway between two rows");
            segments.push_back({a, c});
        }
        return segments;
    }

    void steady(const std::string&, const Dictionary& b, SteadyBuild& build) const override
    {
        b.checkKeywords({"type", "line"});
        for (const auto& s : thinWalls(b, build.dp, build.box)) build.domain.thinWalls.push_back(s);
    }
};

} // namespace

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(BlockTypeTable, sheetPile, [] { return std::make_unique<SheetPileBlock>(); })

} // namespace seep
