// Polygon blocks (blocks/Region.H): their lattice, the points on shared edges, the wall layers
// along any edge, and the errors for polygons that are not one (file, line and vertex named).
#include "BlockType.H"
#include "ParticleBlocks.H"
#include "Region.H"

#include "InputErrorText.H"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

using namespace seep;

namespace {

const std::filesystem::path damCase = std::filesystem::path(SEEPSPH_SOURCE_DIR) / "tutorials/seepage/rectangularDam";

const auto errorOf = test::inputErrorOf;

ParticleTable generate(const std::string& blocks, double dp = 0.5, const std::string& extra = "")
{
    const CaseSettings settings = readCaseSettings(damCase);
    const std::string text = "dp " + std::to_string(dp) + ";\n" + extra + "blocks\n(\n" + blocks + ");\n";
    return generateParticles(Dictionary::parse(text, "system/blockParticlesDict"), settings, damCase);
}

Region region(const std::string& entry, double dp = 0.5)
{
    const Dictionary d = Dictionary::parse(entry, "system/blockParticlesDict");
    return readRegion(d, dp, std::nullopt);
}

std::string polygonError(const std::string& entry, double dp = 0.5)
{
    return errorOf([&] { region(entry, dp); });
}

// Lattice points as integer pairs (2x/dp, 2y/dp), exact for points (i + 1/2) dp.
std::multiset<std::pair<long, long>> keys(const std::vector<Point2>& points, double dp)
{
    std::multiset<std::pair<long, long>> k;
    for (const Point2& p : points) k.insert({std::lround(2.0 * p[0] / dp), std::lround(2.0 * p[1] / dp)});
    return k;
}

const std::string base = "    base { type wall; box (-8 0) (40 12); sides (bottom); layers 4; }\n";

} // namespace

TEST(PolygonBlocks, ABoxWrittenAsAPolygonFillsTheSameLattice)
{
    const double dp = 0.25;
    const Region box = region("box (-2 0) (3 4.5);", dp);
    const Region poly = region("polygon ((-2 0) (3 0) (3 4.5) (-2 4.5) (-2 0));", dp);
    const Region clockwise = region("polygon ((-2 0) (-2 4.5) (3 4.5) (3 0) (-2 0));", dp);
    EXPECT_EQ(keys(box.lattice(dp), dp), keys(poly.lattice(dp), dp));
    EXPECT_EQ(keys(clockwise.lattice(dp), dp), keys(poly.lattice(dp), dp));
    EXPECT_EQ(box.lattice(dp).size(), 20u * 18u);
    EXPECT_DOUBLE_EQ(clockwise.area(), 22.5); // counterclockwise once read
}

TEST(PolygonBlocks, PolygonsSharingASlopePartitionTheLattice)
{
    // A 10 x 5 box cut along slopes: 1:1 and 2:1 through lattice points (points (i + 1/2) dp lie
    // on y = x), and one that misses them. Each lattice point of the box belongs to exactly one of
    // the two parts: no gap, no double (so no overlap error) along any shared edge.
    const double dp = 0.5;
    const Region whole = region("box (0 0) (10 5);", dp);
    for (const std::string cut : {"(5 5)", "(0 0) (10 5)", "(3.3 5)"})
    {
        const std::string left =
            cut == "(0 0) (10 5)" ? "polygon ((0 0) (10 5) (0 5) (0 0));" : "polygon ((0 0) " + cut + " (0 5) (0 0));";
        const std::string right = cut == "(0 0) (10 5)" ? "polygon ((0 0) (10 0) (10 5) (0 0));"
                                                        : "polygon ((0 0) (10 0) (10 5) " + cut + " (0 0));";
        auto together = keys(region(left, dp).lattice(dp), dp);
        const auto r = keys(region(right, dp).lattice(dp), dp);
        together.insert(r.begin(), r.end());
        EXPECT_EQ(together, keys(whole.lattice(dp), dp)) << cut;
    }
}

TEST(PolygonBlocks, ALatticeCountsItsArea)
{
    // A 2:1 embankment, 40 m at the base, 10 m high, crest 0 m wide: 200 m2. Each point stands for
    // dp^2; the count departs from area / dp^2 by the cells cut by the boundary, at most the
    // perimeter over dp (one cell per dp of boundary).
    for (double dp : {0.5, 0.25, 0.1})
    {
        const Region dam = region("polygon ((0 0) (40 0) (20 10) (0 0));", dp);
        const double n = double(dam.lattice(dp).size());
        const double perimeter = 40.0 + 2.0 * std::hypot(20.0, 10.0);
        EXPECT_LE(std::abs(n * dp * dp - 200.0), perimeter * dp) << dp;
        for (const Point2& p : dam.lattice(dp))
        {
            EXPECT_GE(p[1], 0.0);
            EXPECT_LE(p[1], 0.5 * std::min(p[0], 40.0 - p[0]) + 1e-12);
        }
    }
}

TEST(PolygonBlocks, AnEmbankmentBetweenItsReservoirAndItsTailWater)
{
    // the water against both slopes and the soil share no lattice point (they may: water is in the
    // soil's pores; here they must not, the water stops at the slope)
    const std::string blocks = "    reservoir { type fluid; polygon ((-8 0) (0 0) (16 8) (-8 8) (-8 0)); level 8; }\n"
                               "    tail      { type fluid; polygon ((36 0) (40 0) (40 2) (32 2) (36 0)); }\n"
                               "    dam       { type soil; polygon ((0 0) (36 0) (24 6) (12 6) (0 0)); zone dam; }\n" +
                               base;
    ParticleTable t;
    ASSERT_NO_THROW(t = generate(blocks));
    std::map<std::pair<long, long>, int> kindAt;
    long soil = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
    {
        const auto k = std::make_pair(std::lround(4.0 * t.positions[i][0]), std::lround(4.0 * t.positions[i][1]));
        if (t.type[i] == long(Kind::wall)) continue;
        if (t.type[i] == long(Kind::soil)) ++soil;
        EXPECT_EQ(kindAt.count(k), 0u) << t.positions[i][0] << ' ' << t.positions[i][1];
        kindAt[k] = int(t.type[i]);
    }
    EXPECT_LE(std::abs(double(soil) * 0.25 - 36.0 * 6.0 + 0.5 * 6.0 * 12.0 * 2.0), 80.0 * 0.5);
}

TEST(PolygonBlocks, WallLayersAlongSlopingEdges)
{
    // A V-shaped tank: water in the triangle, four layers of wall beyond both slopes, wrapped
    // round the corner at the bottom, none above the rims.
    const double dp = 0.25;
    const std::string tank = "polygon ((0 4) (4 0) (8 4) (0 4))";
    const ParticleTable t = generate(
        "    water { type fluid; " + tank + "; }\n    tank { type wall; " + tank + "; sides (0 1); layers 4; }\n", dp);
    const Region inside = region(tank + ";", dp);
    long walls = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
    {
        if (t.type[i] != long(Kind::wall)) continue;
        ++walls;
        const double x = t.positions[i][0], y = t.positions[i][1];
        EXPECT_FALSE(inside.contains(x, y));
        EXPECT_LT(y, 4.0) << x; // nothing above the rims (the top edge is not listed)
        double along;
        const double d =
            std::min(distanceToEdge(inside.ring, 0, x, y, along), distanceToEdge(inside.ring, 1, x, y, along));
        EXPECT_LT(d, 4 * dp + 1e-12) << x << ' ' << y;
    }
    // two bands 4 dp thick along edges of 4 sqrt(2) m, plus the wedge round the bottom corner
    // (a quarter disc of radius 4 dp): in cells of dp^2, within a cell per dp of the bands' edges
    const double band = 2.0 * 4.0 * std::sqrt(2.0) * 4.0 * dp + 0.25 * M_PI * std::pow(4.0 * dp, 2);
    EXPECT_NEAR(double(walls) * dp * dp, band, 4.0 * 4.0 * std::sqrt(2.0) * dp);
    // the edges by number as written, the same for a polygon written clockwise
    const ParticleTable cw = generate("    tank { type wall; polygon ((8 4) (4 0) (0 4) (8 4)); sides (0 1); "
                                      "layers 4; }\n",
                                      dp);
    EXPECT_EQ(long(cw.size()), walls);
}

TEST(PolygonBlocks, BadPolygonsNameTheirVertex)
{
    const std::string f = "system/blockParticlesDict:";
    EXPECT_EQ(polygonError("polygon\n(\n    (0 0)\n    (4 0)\n    (4 3)\n);"),
              f + "5: keyword 'polygon': the polygon is not closed: its last vertex (4 3) is not its first (0 0); "
                  "repeat the first vertex at the end");
    EXPECT_EQ(polygonError("polygon\n(\n    (0 0)\n    (4 0)\n    (0 3)\n    (4 3)\n    (0 0)\n);"),
              f + "6: keyword 'polygon': the polygon crosses itself: edge 1 from (4 0) to (0 3) meets edge 3 from "
                  "(4 3) to (0 0) at (2 1.5); list the vertices in order around the boundary");
    EXPECT_EQ(polygonError("polygon ((0 0) (4 0) (4 0) (0 3) (0 0));"),
              f + "1: keyword 'polygon': vertex 2 (4 0) repeats its neighbour: the edge between them has no length");
    EXPECT_EQ(
        polygonError("polygon ((0 0) (2 1) (4 2) (0 0));"),
        f + "1: keyword 'polygon': the polygon is degenerate: its vertices lie on one line and it encloses no area");
    EXPECT_EQ(polygonError("polygon ((0 0) (4 0) (0 0));"),
              f + "1: keyword 'polygon': a polygon needs at least three vertices and its first repeated at the end (3 "
                  "given); found '((0 0) (4 0) (0 0))'");
    EXPECT_EQ(polygonError("polygon ((0 0) (4 0) (4 3) (6 3) (4 3) (0 3) (0 0));"),
              f + "1: keyword 'polygon': the polygon crosses itself: at vertex 3 (6 3) its boundary turns straight "
                  "back along the edge before it");
    EXPECT_EQ(polygonError("polygon ((0 0) (10 0) (10 0.3) (0 0));", 0.5),
              f + "1: keyword 'polygon': the polygon is thinner than dp (0.500000) everywhere: no part of it holds a "
                  "particle's cell; widen it or refine dp");
    EXPECT_EQ(polygonError("polygon ((0 0) (4 0) 4 3 (0 0));"),
              f + "1: keyword 'polygon': vertex 2 is not a pair (x y); polygon takes its vertices in order, the first "
                  "repeated at the end: polygon ((x0 y0) (x1 y1) (x2 y2) (x0 y0)); found '((0 0) (4 0) 4 3 (0 0))'");
    EXPECT_EQ(polygonError("box (0 0) (1 1);\npolygon ((0 0) (4 0) (4 3) (0 0));"),
              f + "2: keyword 'polygon': a block takes either a box or a polygon, not both");
    // a vertex outside the domain box, on its own line
    EXPECT_EQ(errorOf([&] {
                  generate("    dam { type soil; zone dam; polygon\n    (\n        (0 0)\n        (20 0)\n"
                           "        (10 12)\n        (0 0)\n    );\n    }\n" +
                               base,
                           0.5, "domain (-9 -3) (41 11);\n");
              }),
              f + "9: keyword 'polygon': vertex 2 (10 12) lies outside the domain (-9 -3) (41 11) of "
                  "system/blockParticlesDict: water there would be removed");
    // a wall polygon's sides are its edges
    EXPECT_NE(errorOf([&] {
                  generate("    tank { type wall; polygon ((0 4) (4 0) (8 4) (0 4)); sides (0 3); }\n");
              }).find("keyword 'sides': a polygon's sides are its edges by number, 0 to 2"),
              std::string::npos);
}

// A sheet pile (blocks/SheetPileBlock.C) is a line that holds no particles and takes no space;
// lines that cannot be one are refused with their point's line.
TEST(PolygonBlocks, SheetPilesAreLinesOffTheLattice)
{
    const double dp = 0.5;
    const std::string water = "    water { type fluid; box (0 0) (8 4); }\n";
    const ParticleTable with = generate(water + "    pile { type sheetPile; line ((4 5) (4 1)); }\n", dp);
    const ParticleTable without = generate(water, dp);
    EXPECT_EQ(with.size(), without.size());
    const std::string f = "system/blockParticlesDict:";
    const auto error = [&](const std::string& pile, const std::string& extra = "") {
        return errorOf([&] { generate(water + "    pile { type sheetPile; " + pile + " }\n", dp, extra); });
    };
    EXPECT_EQ(error("line ((4.25 5) (4.25 1));"),
              f + "5: keyword 'line': the segment from point 0 (4.25 5) to point 1 (4.25 1) runs through the "
                  "particle position (4.25 1.25) (particles lie at (i + 1/2) dp): move it off the lattice, e.g. onto "
                  "x = i dp or y = j dp, halfway between two rows");
    EXPECT_EQ(error("line ((4 5) (4 4.8));"),
              f + "5: keyword 'line': the segment from point 0 (4 5) to point 1 (4 4.8) is shorter than dp = "
                  "0.500000 (a pile is resolved on the particle spacing)");
    EXPECT_EQ(error("line ((4 5) (4 1));", "domain (-1 -1) (9 4.5);\n"),
              f + "6: keyword 'line': point 0 (4 5) lies outside the domain (-1 -1) to (9 4.5)");
    EXPECT_EQ(error("line ((4 5));"),
              f + "5: keyword 'line': a sheet pile needs two points or more; line takes the pile's points in order, "
                  "two or more: line ((x0 y0) (x1 y1)); found '((4 5))'");
    EXPECT_EQ(error(""), f + "5: keyword 'type': a sheetPile block needs its line: line takes the pile's points in "
                             "order, two or more: line ((x0 y0) (x1 y1))");
    EXPECT_EQ(error("line ((4 5) (4 1)); box (0 0) (1 1);"),
              f + "5: unknown keyword 'box'; valid keywords: line, type");
}
