// A drain (blocks/DrainBlock.C) under a vertical soil column (tests/integration/cases/drainedColumn):
// soil of height L = 1 m on the drain, a pond hw = 0.5 m deep over it held by an inlet. The water
// leaves the column's base at atmospheric pressure, so the head falls from L + hw at the top to 0
// at the base: Darcy's law gives q = K (L + hw) / L per unit area, and the pore pressure rises
// linearly from 0 at the base to rho g hw at the top, p = rho g hw y / L.
#include "CaseRun.H"

using namespace seep;
using namespace seep::test;

TEST(Drain, ColumnDrainsAtAtmosphericPressure)
{
    const double K = 0.05, L = 1.0, hw = 0.5, width = 0.5, rho = 1000.0, g = 9.81, dp = 0.05;
    CaseRun c("tests/integration/cases/drainedColumn", "drainedColumn");
    c.replace("system/controlDict", "endTime         10;", "endTime         20;");
    ASSERT_TRUE(c.runs({"blockParticles", "seepSphFoam"}));

    // Discharge from the water balance's counters over t = 2 .. 20 s (steady from about 1 s on).
    // Tolerance 5 %, as for the horizontal soil column (soilColumnTest.C): the inlet loses 2-3 %
    // of its head across its interface, and the volumes come in particles of dp^2 (one particle in
    // the window is 0.36 % of it). The water in the pond swings by about three particles
    // (0.008 m2), which over the 8 s window the test had (2 .. 10 s) moved the inflow by up to
    // 3 %: measured on 2026-12-24 with the same build, 2 .. 10 s -4.6 % and 10 .. 20 s -2.9 %.
    // Measured on 2026-12-15 (2 .. 10 s): drain and inflow +3.3 %; on 2026-12-24 (the density
    // diffusion mended at the soil's faces, the water's masses filling their cells): drain +2.4 %,
    // inflow -1.3 %; later that day (the drain completing the soil's sum, the kernel gradient
    // over its lattice moment), 2 .. 20 s: drain +0.5 %, inflow -3.6 %.
    const auto balance = CaseRun::readTable(c.dir() / "postProcessing/balance/0/waterBalance.dat");
    const auto at = [&](double t, std::size_t column) {
        for (const auto& row : balance)
            if (std::abs(row[0] - t) < 0.01) return row[column];
        ADD_FAILURE() << "no waterBalance row at t = " << t;
        return 0.0;
    };
    const double expected = K * (L + hw) / L * width;
    const double inflow = (at(20.0, 2) - at(2.0, 2)) / 18.0, drained = (at(20.0, 3) - at(2.0, 3)) / 18.0;
    EXPECT_NEAR(drained, expected, 0.05 * expected);
    EXPECT_NEAR(inflow, expected, 0.05 * expected);
    EXPECT_LT(std::abs(balance.back()[4]), 1e-9); // every particle that entered the drain counted out

    // flowRate's own columns: the inlet's and the drain's discharge, the drain's part of the outflow
    const auto rates = CaseRun::readTable(c.dir() / "postProcessing/flowRate/0/flowRate.dat");
    EXPECT_NEAR(CaseRun::mean(rates, 4, 2.0, 20.0), drained, 0.05 * expected);
    EXPECT_NEAR(CaseRun::mean(rates, 2, 2.0, 20.0), CaseRun::mean(rates, 4, 2.0, 20.0), 1e-12);

    // Pressure at y = 0.25, 0.5, 0.75 m (means over 2 .. 20 s) within 3 % of the total head,
    // rho g (L + hw) (the inlet's loss across its interface, as above); the straight line through
    // them meets p = 0 within dp/2 of the base (where the drain's face lies between the last row of
    // water in the soil and the drain). Measured on 2026-12-15: -83, -126, -257 Pa (of 441); the
    // line's zero 0.0007 m below the base. On 2026-12-24: -109, -90, -81 Pa, the slope within
    // 1.2 % of rho g hw / L (7 % short before), the zero 0.0247 m above the base, at the last row
    // of water (dp/2): the soil's kernel sum fell across the face and the drag of the fringe beyond
    // it left with the water the drain took. With the drain completing the soil's sum
    // (soil/SoilCoupling.H), later that day (2 .. 20 s): +19, +14, +2 Pa, the slope within 0.7 %,
    // the zero 0.006 m below the base (0.025 m above it at 2 .. 10 s without the completion, the
    // same build else).
    const auto p = CaseRun::readTable(c.dir() / "postProcessing/probes/0/p");
    const double ys[] = {0.25, 0.5, 0.75};
    double pm[3];
    for (int i = 0; i < 3; ++i)
    {
        pm[i] = CaseRun::mean(p, std::size_t(i + 1), 2.0, 20.0);
        EXPECT_NEAR(pm[i], rho * g * hw * ys[i] / L, 0.03 * rho * g * (L + hw)) << "y = " << ys[i];
    }
    // the total head probes sample, h = y + p/(rho g): (L + hw) y / L, to the same tolerance
    const auto h = CaseRun::readTable(c.dir() / "postProcessing/probes/0/h");
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(CaseRun::mean(h, std::size_t(i + 1), 2.0, 20.0), (L + hw) * ys[i] / L, 0.03 * (L + hw))
            << "y = " << ys[i];
    const double slope = (pm[2] - pm[0]) / (ys[2] - ys[0]);
    const double zero = ys[0] - pm[0] / slope;
    EXPECT_NEAR(zero, 0.0, 0.5 * dp);
    EXPECT_TRUE(c.nothingLost());
}

// The same column saturated, without the pond, draining (waterInSoil pore: water fills the pores,
// docs/model.md section 1). With the pressure zero at the falling surface and at the base, the
// gradient is 1 throughout the saturated water: q = K, and the pores empty from the top, so the
// surface falls at the pore velocity K / phi = 0.1 m/s (the paper's model, its water holding
// 1/phi times the pores' volume, at K: twice as slow), from L at t = 0 to the base at
// phi L / K = 10 s, while the drain takes K w.
TEST(Drain, ASaturatedColumnEmptiesAtThePoreVelocity)
{
    const double K = 0.05, L = 1.0, phi = 0.5, width = 0.5, dp = 0.05;
    CaseRun c("tests/integration/cases/drainedColumn", "drainingColumn");
    c.replace("system/blockParticlesDict", "    pond    { type fluid; box (0 $L) (0.5 $level); }\n", "");
    c.replace("system/blockParticlesDict", "    feed    { type inlet; plane 0; base $L; level $level; layers 4; }\n",
              "");
    c.replace("system/blockParticlesDict", "(0.5 $L); level $level; }", "(0.5 $L); }");
    c.replace("system/blockParticlesDict", "level           1.5;", "");
    c.append("constant/porousProperties", "waterInSoil pore;");
    c.replace("system/controlDict", "    balance     { type waterBalance; writeInterval 0.5; }",
              "    balance     { type waterBalance; writeInterval 0.5; }\n"
              "    surface     { type freeSurface; writeInterval 1; xRange (0.1 0.4); spacing 0.1; }");
    ASSERT_TRUE(c.runs({"blockParticles", "seepSphFoam"}));

    // The free surface function object (each particle's kernel at its own smoothing length) from
    // the start on: at 0 s too, written before the first step (the water's kernels were unset there
    // until 2026-12-24 and the line came out empty), within dp of the same line at each second.
    for (int t = 0; t <= 8; ++t)
    {
        const auto line = CaseRun::readTable(c.dir() / "postProcessing/surface" / std::to_string(t) / "freeSurface.xy");
        ASSERT_EQ(line.size(), 3u) << "t = " << t << " s"; // x = 0.15, 0.25, 0.35
        for (const auto& row : line) EXPECT_NEAR(row[1], L - K / phi * t, dp) << "t = " << t << " s, x = " << row[0];
    }

    // The surface, half a spacing above the highest water, within dp/2 of L - (K/phi) t at each
    // second to 9 s. Measured on 2026-12-23: 0.012-0.015 m below (the highest row's own half
    // spacing, and the soil's smoothed face holding a little more than phi at the top).
    // The water's rest volume, phi w times the surface's height, falls at K w between 2 and 8 s
    // within 2 % (one particle of the 240 that leave). Measured: 0.3 %.
    const auto water = [&](int t, double& top) {
        const auto x = readVectorField(c.dir() / std::to_string(t) / "positions");
        const auto type = readLabelField(c.dir() / std::to_string(t) / "type");
        const auto mass = readScalarField(c.dir() / std::to_string(t) / "mass");
        double volume = 0.0;
        top = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i)
            if (type[i] == 0) volume += mass[i] / 1000.0, top = std::max(top, x[i][1]);
        return volume;
    };
    for (int t = 1; t <= 9; ++t)
    {
        double top = 0.0;
        water(t, top);
        EXPECT_NEAR(top + 0.5 * dp, L - K / phi * t, 0.5 * dp) << "t = " << t << " s";
    }
    double top = 0.0;
    const double rate = (water(2, top) - water(8, top)) / 6.0;
    EXPECT_NEAR(rate, K * width, 0.02 * K * width);
    EXPECT_TRUE(c.nothingLost());
}
