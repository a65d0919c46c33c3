// Thin walls (walls/ThinWalls.H): what a particle sees across a line, and the rates of the water
// beside one.
#include "Exchange.H"
#include "RateEvaluator.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace seep;

namespace {

ThinWalls<2> pile(double x, double y0, double y1, double dp, double support)
{
    ThinWalls<2> t;
    t.build({{Vec<2>(x, y0), Vec<2>(x, y1)}}, dp);
    t.setUp(WallParticles<2>(), support);
    return t;
}

} // namespace

// Sight across a pile from (0 0) to (0 -1): cut where the joining segment crosses it, not below
// its tip; a pair through the tip itself is cut, seen the same from either end; a point on the
// line is on one side.
TEST(ThinWalls, SightIsCutAcrossTheLineOnly)
{
    const ThinWalls<2> t = pile(0.0, 0.0, -1.0, 0.1, 0.3);
    const Vec<2> a(-0.05, -0.5), b(0.05, -0.5), belowA(-0.05, -1.2), belowB(0.05, -1.2);
    EXPECT_TRUE(t.blocks(a, b));
    EXPECT_TRUE(t.blocks(b, a));
    EXPECT_FALSE(t.blocks(belowA, belowB));
    EXPECT_FALSE(t.blocks(a, Vec<2>(-0.2, -0.3)));
    EXPECT_FALSE(t.blocks(Vec<2>(-0.05, 0.2), Vec<2>(0.05, 0.2))); // above its head
    // through the tip exactly, either way round
    EXPECT_TRUE(t.blocks(Vec<2>(-0.05, -0.95), Vec<2>(0.05, -1.05)));
    EXPECT_TRUE(t.blocks(Vec<2>(0.05, -1.05), Vec<2>(-0.05, -0.95)));
    // a point on the line is on the side its normal points to ((b - a) turned anticlockwise: +x)
    EXPECT_FALSE(t.blocks(Vec<2>(0.0, -0.5), b));
    EXPECT_TRUE(t.blocks(Vec<2>(0.0, -0.5), a));
    EXPECT_EQ(t.crossed(a, b), 0);
    EXPECT_EQ(t.crossed(belowA, belowB), -1);
    // the images: across the line, velocities' normal part reversed
    EXPECT_NEAR((t.mirror(Vec<2>(-0.05, -0.5), 0) - Vec<2>(0.05, -0.5)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((t.reflect(Vec<2>(1.0, 2.0), 0) - Vec<2>(-1.0, 2.0)).norm(), 0.0, 1e-15);
    EXPECT_TRUE(t.near(a));
    EXPECT_FALSE(t.near(Vec<2>(-0.31, -0.5)));
    EXPECT_TRUE(t.near(Vec<2>(0.0, -1.29)));
    EXPECT_FALSE(t.near(Vec<2>(0.0, -1.31)));
}

namespace {

// Water at rest in hydrostatic state on a base wall, x from x0 to `width`, up to `level` over
// x < `split` and `levelRight` beyond; walls at x < x0 and x > width. Hydrostatic for the
// equation of state: its enthalpy linear in depth (EquationOfState.H; p = rho0 g (level - y) is
// not, by rho g^2 / c^2 in p'', 0.6 % of the depth's pressure at c0 = 20 m/s).
System<2> tank(double width, double split, double level, double levelRight, double dp, double x0 = 0.0)
{
    System<2> sys;
    sys.dp = dp;
    sys.h = 1.5 * dp;
    sys.g = Vec<2>(0.0, -9.81);
    sys.constants.eos.c0 = 20.0;
    long id = 0;
    for (int j = 0; (j + 0.5) * dp < std::max(level, levelRight); ++j)
        for (int i = 0; (i + 0.5) * dp < width; ++i)
        {
            const double x = (i + 0.5) * dp, y = (j + 0.5) * dp, top = x < split ? level : levelRight;
            if (y > top || x < x0) continue;
            const auto& eos = sys.constants.eos;
            const double rho = eos.continuedDensity(eos.rho0, 9.81 * (top - y));
            sys.fluid.add(Vec<2>(x, y), Vec<2>::Zero(), rho, eos.pressure(rho), 1000.0 * dp * dp, Kind::fluid, id++);
        }
    const auto wall = [&](double x, double y) {
        sys.wall.x.emplace_back(x, y);
        sys.wall.v.push_back(Vec<2>::Zero());
        sys.wall.vNoSlip.push_back(Vec<2>::Zero());
        sys.wall.rho.push_back(1000.0);
        sys.wall.p.push_back(0.0);
        sys.wall.mass.push_back(1000.0 * dp * dp);
        sys.wall.id.push_back(id++);
    };
    for (int j = -3; (j + 0.5) * dp < 2.0; ++j)
        for (int i = -3; (i + 0.5) * dp < width + 3 * dp; ++i)
        {
            const double x = (i + 0.5) * dp, y = (j + 0.5) * dp;
            if (y < 0 || x < x0 || x > width) wall(x, y);
        }
    sys.fluid.use({false, false});
    sys.domainMin = Vec<2>(-1, -1);
    sys.domainMax = Vec<2>(width + 1, 3);
    return sys;
}

} // namespace

// Water beside a pile is held as beside an ordinary wall: where the pile hides the view, the
// images of this side's water stand where a wall's dummies would, with this side's pressure only,
// however different the level across. Tank 2 m wide split by a pile at x = 1 from the base to
// above the water, levels 1 m and 0.5 m, in hydrostatic state: the rates of the water of either
// side a kernel support or more below the surface equal those of the same water in a tank whose
// side at x = 1 is an ordinary wall. An image carries its particle's state continued to it at
// rest, a dummy the Shepard average of the water it sees continued alike, both exactly at rest
// (walls/WallPressure.H), so the two agree to the rates' float storage: 1e-5 m/s2 and
// 1e-5 kg/m3/s, a few units in the last place of rates up to 10 (measured on 2026-12-24: 4e-13 and
// 0; with the pressure continued to first order and the tank's pressure rho0 g (level - y), they
// differed by 0.11 % of g at the pile's foot and, the density diffusion summed over the walls, by
// 0.15 kg/m3/s). Near the
// surface they differ (0.6 m/s2 in the top row): a wall's dummies stand above the water, images
// do not.
TEST(ThinWalls, WaterBesideAPileSeesAWall)
{
    const double dp = 0.1;
    SchemeSettings schemes;
    System<2> split = tank(2.0, 1.0, 1.0, 0.5, dp);
    split.thinWalls.build({{Vec<2>(1.0, 0.0), Vec<2>(1.0, 1.5)}}, dp);
    System<2> walled = tank(1.0, 1.0, 1.0, 1.0, dp), walledRight = tank(2.0, 1.0, 0.5, 0.5, dp, 1.0);
    for (System<2>* s : {&split, &walled, &walledRight})
    {
        const auto rates = makeRateEvaluator(schemes, *s);
        s->setUpCellLists(rates->support());
        rates->evaluate(*s);
    }
    int compared = 0;
    double largest = 0.0, largestRho = 0.0;
    for (const System<2>* w : {&walled, &walledRight})
        for (std::size_t a = 0; a < w->fluid.size(); ++a)
        {
            const System<2>& walled = *w;
            const Vec<2> x = walled.fluid.x[a];
            if (x[1] > (x[0] < 1.0 ? 1.0 : 0.5) - 0.3) continue; // a support below the surface
            std::size_t b = 0;
            while (b < split.fluid.size() && (split.fluid.x[b] - x).norm() > 1e-12) ++b;
            ASSERT_LT(b, split.fluid.size());
            SCOPED_TRACE("particle at (" + std::to_string(x[0]) + ", " + std::to_string(x[1]) + ")");
            const double dv = (split.fluid.dvdt[b] - walled.fluid.dvdt[a]).norm();
            EXPECT_NEAR(dv, 0.0, 1e-5);
            EXPECT_NEAR(split.fluid.drhodt[b], walled.fluid.drhodt[a], 1e-5);
            largest = std::max(largest, dv);
            largestRho = std::max(largestRho, std::abs(double(split.fluid.drhodt[b] - walled.fluid.drhodt[a])));
            ++compared;
        }
    EXPECT_GT(compared, 50);
    std::cout << "largest difference in dv/dt " << largest << " m/s2, in d rho/dt " << largestRho << " kg/m3/s\n";
}

// A step across the pile is undone, one into the band dp/4 round it stopped at its edge, round the
// tip too; the velocity into the wall is removed, along it kept.
TEST(ThinWalls, WaterIsKeptOffTheLine)
{
    const ThinWalls<2> t = pile(0.0, 0.0, -1.0, 0.1, 0.3);
    FluidParticles<2> f;
    const auto step = [&](Vec<2> from, Vec<2> to, Vec<2> v) {
        f = FluidParticles<2>();
        f.add(to, v, 1000.0, 0.0, 10.0, Kind::fluid, 0);
        f.x0[0] = from;
        f.v0[0] = v;
        return t.keepFrom(f, 0);
    };
    EXPECT_TRUE(step(Vec<2>(-0.04, -0.5), Vec<2>(0.01, -0.49), Vec<2>(1.0, 0.2))); // across
    EXPECT_EQ(f.x[0], Vec<2>(-0.04, -0.5));
    EXPECT_NEAR(f.v[0][0], 0.0, 1e-15);
    EXPECT_NEAR(f.v[0][1], 0.2, 1e-15);
    EXPECT_TRUE(step(Vec<2>(-0.04, -0.5), Vec<2>(-0.01, -0.49), Vec<2>(1.0, 0.2))); // into the band
    EXPECT_NEAR(f.x[0][0], -0.025, 1e-15);
    EXPECT_NEAR(f.x[0][1], -0.49, 1e-15);
    EXPECT_NEAR(f.v0[0][0], 0.0, 1e-15);
    EXPECT_TRUE(step(Vec<2>(0.04, -1.05), Vec<2>(0.0, -1.01), Vec<2>(-1.0, 1.0))); // round the tip
    EXPECT_NEAR(f.x[0][0], 0.0, 1e-15);
    EXPECT_NEAR(f.x[0][1], -1.025, 1e-15);
    EXPECT_NEAR(f.v[0][0], -1.0, 1e-15); // along the band's edge: kept
    EXPECT_NEAR(f.v[0][1], 0.0, 1e-15);
    EXPECT_FALSE(step(Vec<2>(0.04, -1.05), Vec<2>(-0.04, -1.05), Vec<2>(-1.0, 0.0))); // under the tip
    EXPECT_FALSE(step(Vec<2>(-0.06, -0.5), Vec<2>(-0.05, -0.5), Vec<2>(1.0, 0.0)));   // beside it
}
