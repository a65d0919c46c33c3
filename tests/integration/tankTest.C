// Hydrostatic tank (tutorials/hydrostatic/tank at dp = 0.04 m): water 1 m deep at rest must stay
// at rest with the hydrostatic pressure p = rho0 g (H - y).
// Figures quoted below as measured come from the symplectic time integration, the default until
// 2026-12-14; the test passes with Verlet, the default since (docs/accuracy.md).
#include "CaseRun.H"

#include <algorithm>

using namespace seep;
using namespace seep::test;

TEST(HydrostaticTank, PressureAndRest)
{
    CaseRun c("tutorials/hydrostatic/tank", "tank");
    c.append("system/blockParticlesDict", "dp 0.04;");
    c.append("system/controlDict", "endTime 5;\nwriteInterval 1;");
    ASSERT_TRUE(c.runs({"blockParticles", "seepSphFoam"}));

    // Probes at y = 0.05, 0.5, 0.9 below the 1 m surface. Mean over the last 2 s: the acoustic
    // oscillation started by the lattice start (period 4H/c0 = 0.1 s) averages out over 20 periods.
    // Tolerance: rho0 g dp / 2 = 196 Pa, the head of the half spacing by which the top row of
    // particles lies below the nominal level, the resolution limit of where the surface is.
    const auto p = CaseRun::readTable(c.dir() / "postProcessing/probes/0/p");
    const double ys[] = {0.05, 0.5, 0.9};
    for (int i = 0; i < 3; ++i)
    {
        const double expected = 1000.0 * 9.81 * (1.0 - ys[i]);
        EXPECT_NEAR(CaseRun::mean(p, std::size_t(i + 1), 3.0, 5.0), expected, 0.5 * 1000.0 * 9.81 * 0.04)
            << "probe at y = " << ys[i];
    }

    // At rest. The lattice start is not an exact discrete equilibrium at the free surface: the
    // surface rows settle by up to dp/2, which, undamped, would give speeds up to sqrt(g dp)
    // = 0.63 m/s = 20 % of sqrt(g H). Viscosity and density diffusion must have removed most of
    // it: the largest speed below 5 % of sqrt(g H) and the mean below 1 % of it (measured at
    // 2.2 % and 0.32 % on 2026-12-13), and the kinetic energy must not grow.
    auto speeds = [&](const std::string& time) {
        const auto U = readVectorField(c.dir() / time / "U");
        const auto type = readLabelField(c.dir() / time / "type");
        std::vector<double> v;
        for (std::size_t i = 0; i < U.size(); ++i)
            if (type[i] == 0) v.push_back(std::hypot(U[i][0], U[i][1]));
        return v;
    };
    auto kinetic = [&](const std::string& time) {
        double k = 0.0;
        for (double v : speeds(time)) k += 0.5 * v * v;
        return k;
    };
    const double vRef = std::sqrt(9.81 * 1.0);
    const auto v = speeds("5");
    double vmax = 0.0, vmean = 0.0;
    for (double s : v)
    {
        vmax = std::max(vmax, s);
        vmean += s / double(v.size());
    }
    EXPECT_LT(vmax, 0.05 * vRef);
    EXPECT_LT(vmean, 0.01 * vRef);
    double kBefore = 0.0;
    for (const char* t : {"1", "2", "3", "4"}) kBefore = std::max(kBefore, kinetic(t));
    EXPECT_LE(kinetic("5"), kBefore);
    EXPECT_TRUE(c.nothingLost());
}

// The same tank held for 60 s at dp = 0.1 m (10 particles deep): nothing may drift, creep or
// grow over the 24 000 acoustic periods 4H/c0 of the run; with either time integrator (the
// Verlet scheme's centred update is the one prone to growing spurious modes).
class HeldTank : public ::testing::TestWithParam<const char*>
{};

TEST_P(HeldTank, SixtySeconds)
{
    const double dp = 0.1, H = 1.0, g = 9.81, rho0 = 1000.0, c0 = 40.0;
    const std::string scheme = GetParam();
    CaseRun c("tutorials/hydrostatic/tank", "tank60" + scheme);
    c.append("system/blockParticlesDict", "dp 0.1;");
    c.append("system/sphSchemes", "timeIntegration " + scheme + ";");
    c.append("system/controlDict", "endTime 60;\nwriteInterval 10;\nlogInterval 100000;");
    ASSERT_TRUE(c.runs({"blockParticles", "seepSphFoam"}));

    // Pressure over the last 10 s within rho0 g dp / 2 of hydrostatic (as above).
    const auto p = CaseRun::readTable(c.dir() / "postProcessing/probes/0/p");
    const double ys[] = {0.05, 0.5, 0.9};
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(CaseRun::mean(p, std::size_t(i + 1), 50.0, 60.0), rho0 * g * (H - ys[i]), 0.5 * rho0 * g * dp)
            << "probe at y = " << ys[i];

    // Every 10 s: density within the hydrostatic range g H / c0^2 (0.61 %) plus half of it again
    // for the acoustic ringing; no speed above 5 % of sqrt(g H), and the kinetic energy after the
    // start's settling (10 s) never above its value then. Measured on 2026-12-14: pressure +200,
    // +89, +95 Pa; density 0.59 %; vmax 1.3 % of sqrt(g H) at 10 s, 0.01 % at 60 s; kinetic energy
    // down by five orders from 10 to 60 s (at dp = 0.05 m: +186, +66, +30 Pa, four orders).
    double k10 = 0.0;
    for (int t = 10; t <= 60; t += 10)
    {
        const std::string time = std::to_string(t);
        const auto U = readVectorField(c.dir() / time / "U");
        const auto rho = readScalarField(c.dir() / time / "rho");
        const auto type = readLabelField(c.dir() / time / "type");
        double k = 0.0, vmax = 0.0, deviation = 0.0;
        for (std::size_t i = 0; i < U.size(); ++i)
        {
            if (type[i] != 0) continue;
            const double v2 = U[i][0] * U[i][0] + U[i][1] * U[i][1];
            k += 0.5 * v2;
            vmax = std::max(vmax, std::sqrt(v2));
            deviation = std::max(deviation, std::abs(rho[i] / rho0 - 1.0));
        }
        if (t == 10) k10 = k;
        EXPECT_LT(deviation, 1.5 * g * H / (c0 * c0)) << "t = " << t;
        EXPECT_LT(vmax, 0.05 * std::sqrt(g * H)) << "t = " << t;
        EXPECT_LE(k, k10) << "t = " << t;
    }
    EXPECT_TRUE(c.nothingLost());
}

INSTANTIATE_TEST_SUITE_P(TimeIntegration, HeldTank, ::testing::Values("symplectic", "Verlet"),
                         [](const auto& info) { return std::string(info.param); });

// A tank with sloping sides, 1:1 on the left and 2:1 on the right (the 2:1 slope runs between the
// lattice points, the 1:1 through them), walls as layers along the polygon's edges
// (blocks/WallBlock.C): the water must stay at rest, and its pressure must be that of the
// rectangular tank at the same depth, next to the slopes too.
namespace {

// Water particles in the case's first time directory.
long waterParticles(const CaseRun& c)
{
    const auto type = readLabelField(c.dir() / "0/type");
    return long(std::count(type.begin(), type.end(), 0L));
}

} // namespace

TEST(HydrostaticTank, SlopingSidesHoldWaterAsVerticalOnesDo)
{
    const double dp = 0.04, g = 9.81, rho0 = 1000.0;
    CaseRun sloped("tutorials/hydrostatic/tank", "slopedTank");
    sloped.append("system/blockParticlesDict",
                  "dp 0.04;\n"
                  "blocks\n(\n"
                  "    water { type fluid; polygon ((0 0) (2 0) (4 1) (-1 1) (0 0)); }\n"
                  "    tank  { type wall; polygon ((0 0) (2 0) (4.4 1.2) (-1.2 1.2) (0 0)); "
                  "sides (0 1 3); }\n);\n");
    const std::string probes = "(1 0.05 0)\n            (1 0.5 0)\n            (1 0.9 0)";
    sloped.replace("system/controlDict", probes,
                   "(1 0.05 0)\n            (1 0.5 0)\n            (-0.3 0.5 0)\n"
                   "            (2.8 0.5 0)");
    sloped.append("system/controlDict", "endTime 5;\nwriteInterval 1;");
    ASSERT_TRUE(sloped.runs({"blockParticles", "seepSphFoam"}));
    CaseRun upright("tutorials/hydrostatic/tank", "uprightTank");
    upright.append("system/blockParticlesDict", "dp 0.04;");
    upright.append("system/controlDict", "endTime 5;\nwriteInterval 1;");
    ASSERT_TRUE(upright.runs({"blockParticles", "seepSphFoam"}));

    // The level each tank's water settles to: its lattice area N dp^2 under the level, 2 l for the
    // upright tank 2 m wide, 2 l + l^2/2 + l^2 for the sloped one (the slopes add l^2/2 and l^2).
    const double a = double(waterParticles(sloped)) * dp * dp, levelSloped = (-2.0 + std::sqrt(4.0 + 6.0 * a)) / 3.0;
    const double levelUpright = double(waterParticles(upright)) * dp * dp / 2.0;
    // Pressure above hydrostatic below that level, mean over the last 2 s (tankTest's first test).
    const auto excess = [&](const CaseRun& c, double level, std::size_t column, double y) {
        const auto p = CaseRun::readTable(c.dir() / "postProcessing/probes/0/p");
        return CaseRun::mean(p, column, 3.0, 5.0) - rho0 * g * (level - y);
    };
    // Tolerance: where the staircase of wall particles puts a slope's face is uncertain by dp/2
    // across it, which moves the level by that times the slopes' length over the width at the
    // level (sqrt 2 + sqrt 5 m over 5 m): rho0 g dp/2 (sqrt 2 + sqrt 5)/5 = 143 Pa. Measured on
    // 2026-12-15: +63 Pa at the bottom, +48, +53 and +34 Pa at y = 0.5 (centre, 1:1, 2:1 slope)
    // against the upright tank, which is itself +173 and +65 Pa above hydrostatic.
    const double tolerance = rho0 * g * 0.5 * dp * (std::sqrt(2.0) + std::sqrt(5.0)) / 5.0;
    const double bottom = excess(upright, levelUpright, 1, 0.05), middle = excess(upright, levelUpright, 2, 0.5);
    EXPECT_NEAR(excess(sloped, levelSloped, 1, 0.05), bottom, tolerance) << "centre, y = 0.05";
    EXPECT_NEAR(excess(sloped, levelSloped, 2, 0.5), middle, tolerance) << "centre, y = 0.5";
    EXPECT_NEAR(excess(sloped, levelSloped, 3, 0.5), middle, tolerance) << "0.2 m from the 1:1 slope";
    EXPECT_NEAR(excess(sloped, levelSloped, 4, 0.5), middle, tolerance) << "0.2 m from the 2:1 slope";

    // at rest by the rectangular tank's measures
    const auto U = readVectorField(sloped.dir() / "5/U");
    const auto type = readLabelField(sloped.dir() / "5/type");
    double vmax = 0.0, vmean = 0.0;
    long n = 0;
    for (std::size_t i = 0; i < U.size(); ++i)
        if (type[i] == 0)
        {
            const double v = std::hypot(U[i][0], U[i][1]);
            vmax = std::max(vmax, v);
            vmean += v;
            ++n;
        }
    vmean /= double(n);
    EXPECT_LT(vmax, 0.05 * std::sqrt(g * 1.0));
    EXPECT_LT(vmean, 0.01 * std::sqrt(g * 1.0));
    EXPECT_TRUE(sloped.nothingLost());
}

// The sets function object (src/postProcessing/Sets.H) on the tank at rest (dp = 0.05 m, 1 m of
// water, 2 m wide), in OpenFOAM's layout (one file per set and time: the coordinate, then the
// fields in the order given). A set samples what a probe samples: its point at the probe (1 0.05)
// reads the probe's pressure (to the probes' 6 digits), its head is y + p/(rho0 g); the force is
// the trapezoidal integral of the pressures it writes, to rounding. Physics: the uplift on the base
// equals the weight of the water, rho0 g H W = 19 620 N/m, within 3 %: the base's face reads 2-3 %
// above rho0 g H (uplift +2.35 % measured on 2026-12-15, +1.28 % on 2026-12-24 with the water's
// masses filling their cells, +0.65 % later that day with the kernel gradient over its lattice
// moment, +0.34 % with the density diffusion exact at rest), the tank's known pressure bias (README,
// Known limitations), which this test does not judge (tankTest's first test does, with probes).
TEST(HydrostaticTank, SetsAlongTheBaseAndAVertical)
{
    const double rho0 = 1000.0, g = 9.81, H = 1.0, W = 2.0;
    CaseRun c("tutorials/hydrostatic/tank", "tankSets");
    c.append("system/blockParticlesDict", "dp 0.05;");
    c.replace("system/controlDict", "functions\n{",
              "functions\n{\n    lines\n    {\n        type sets;\n        fields (p h U);\n        writeInterval 1;\n"
              "        sets\n        {\n            base { type uniform; start (0 0 0); end (2 0 0); nPoints 41; }\n"
              "            middle { type uniform; start (1 0.05 0); end (1 0.85 0); nPoints 9; }\n        }\n    }\n");
    c.append("system/controlDict", "endTime 3;\nwriteInterval 1;");
    ASSERT_TRUE(c.runs({"blockParticles", "seepSphFoam"}));
    const auto base = CaseRun::readTable(c.dir() / "postProcessing/lines/3/base_p_h.xy");
    ASSERT_EQ(base.size(), 41u);
    for (const auto& row : base) ASSERT_EQ(row.size(), 3u); // distance, p, h
    const auto middle = CaseRun::readTable(c.dir() / "postProcessing/lines/3/middle_p_h.xy");
    ASSERT_EQ(middle.size(), 9u);
    for (const auto& row : middle)
    {
        const double y = 0.05 + row[0];
        EXPECT_NEAR(row[2], y + row[1] / (rho0 * g), 1e-6) << "y = " << y; // h = y + p/(rho0 g)
    }
    const auto U = CaseRun::readTable(c.dir() / "postProcessing/lines/3/middle_U.xy");
    ASSERT_EQ(U.size(), 9u);
    EXPECT_EQ(U[0].size(), 4u);
    const auto force = CaseRun::readTable(c.dir() / "postProcessing/lines/0/force");
    ASSERT_EQ(force.size(), 4u); // t = 0 .. 3
    double trapezoid = 0.0;
    for (std::size_t i = 1; i < base.size(); ++i) trapezoid += 0.5 * (base[i - 1][1] + base[i][1]) * (W / 40.0);
    EXPECT_NEAR(force.back()[1], trapezoid, 1e-6 * trapezoid);
    EXPECT_NEAR(force.back()[1], rho0 * g * H * W, 0.03 * rho0 * g * H * W);
    const auto probe = CaseRun::readTable(c.dir() / "postProcessing/probes/0/p");
    const auto at3 =
        std::find_if(probe.begin(), probe.end(), [](const auto& r) { return std::abs(r[0] - 3.0) < 1e-9; });
    ASSERT_NE(at3, probe.end());
    EXPECT_NEAR(middle[0][1], (*at3)[1], 1e-5 * (*at3)[1]);
    std::cout << "uplift " << force.back()[1] << " N/m (weight " << rho0 * g * H * W << "), base pressure at x = 1 "
              << base[20][1] << " Pa\n";
}
