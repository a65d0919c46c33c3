// Hydrostatic tank (tutorials/hydrostatic/tank at dp = 0.04 m): water 1 m deep at rest must stay
// at rest with the hydrostatic pressure p = rho0 g (H - y).
// Figures quoted below as measured come from the symplectic time integration, the default until
// 2026-12-14; the test passes with Verlet, the default since (docs/accuracy.md).
#include "CaseRun.H"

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
