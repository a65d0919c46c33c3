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
    ASSERT_TRUE(c.runs({"blockParticles", "seepSphFoam"}));

    // Discharge from the water balance's counters over t = 2 .. 10 s (steady from about 1 s on).
    // Tolerance 5 %, as for the horizontal soil column (soilColumnTest.C): the inlet loses 2-3 %
    // of its head across its interface, and the volumes come in particles of dp^2 (one particle in
    // the 8 s window is 0.8 % of it). Measured on 2026-12-15: drain and inflow +3.3 %.
    const auto balance = CaseRun::readTable(c.dir() / "postProcessing/balance/0/waterBalance.dat");
    const auto at = [&](double t, std::size_t column) {
        for (const auto& row : balance)
            if (std::abs(row[0] - t) < 0.01) return row[column];
        ADD_FAILURE() << "no waterBalance row at t = " << t;
        return 0.0;
    };
    const double expected = K * (L + hw) / L * width;
    const double inflow = (at(10.0, 2) - at(2.0, 2)) / 8.0, drained = (at(10.0, 3) - at(2.0, 3)) / 8.0;
    EXPECT_NEAR(drained, expected, 0.05 * expected);
    EXPECT_NEAR(inflow, expected, 0.05 * expected);
    EXPECT_LT(std::abs(balance.back()[4]), 1e-9); // every particle that entered the drain counted out

    // flowRate's own columns: the inlet's and the drain's discharge, the drain's part of the outflow
    const auto rates = CaseRun::readTable(c.dir() / "postProcessing/flowRate/0/flowRate.dat");
    EXPECT_NEAR(CaseRun::mean(rates, 4, 2.0, 10.0), drained, 0.05 * expected);
    EXPECT_NEAR(CaseRun::mean(rates, 2, 2.0, 10.0), CaseRun::mean(rates, 4, 2.0, 10.0), 1e-12);

    // Pressure at y = 0.25, 0.5, 0.75 m (means over 2 .. 10 s) within 3 % of the total head,
    // rho g (L + hw) (the inlet's loss across its interface, as above); the straight line through
    // them meets p = 0 within dp/2 of the base (where the drain's face lies between the last row of
    // water in the soil and the drain). Measured on 2026-12-15: -83, -126, -257 Pa (of 441); the
    // line's zero 0.0007 m below the base.
    const auto p = CaseRun::readTable(c.dir() / "postProcessing/probes/0/p");
    const double ys[] = {0.25, 0.5, 0.75};
    double pm[3];
    for (int i = 0; i < 3; ++i)
    {
        pm[i] = CaseRun::mean(p, std::size_t(i + 1), 2.0, 10.0);
        EXPECT_NEAR(pm[i], rho * g * hw * ys[i] / L, 0.03 * rho * g * (L + hw)) << "y = " << ys[i];
    }
    // the total head probes sample, h = y + p/(rho g): (L + hw) y / L, to the same tolerance
    const auto h = CaseRun::readTable(c.dir() / "postProcessing/probes/0/h");
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(CaseRun::mean(h, std::size_t(i + 1), 2.0, 10.0), (L + hw) * ys[i] / L, 0.03 * (L + hw))
            << "y = " << ys[i];
    const double slope = (pm[2] - pm[0]) / (ys[2] - ys[0]);
    const double zero = ys[0] - pm[0] / slope;
    EXPECT_NEAR(zero, 0.0, 0.5 * dp);
    EXPECT_TRUE(c.nothingLost());
}
