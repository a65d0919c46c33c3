// The rectangular dam with the Darcy law (tutorials/seepage/rectangularDamDarcy) at the coarse
// dp = 0.5 m (h = 0.75 m, ten particles across the dam): dam L = 5 m, H1 = 10 m, H2 = 2 m,
// K = 0.1 m/s. The steady discharge per unit width is exactly Charny's
// q = K (H1^2 - H2^2) / (2 L) = 0.96 m2/s, and the free surface leaves the downstream face at an
// exit point above the tail water (a seepage face).
// Figures quoted below as measured come from the symplectic time integration, the default until
// 2026-12-14; the test passes with Verlet, the default since (docs/accuracy.md).
#include "CaseRun.H"

using namespace seep;
using namespace seep::test;

TEST(DarcyDam, CharnyDischargeAndSeepageFace)
{
    CaseRun c("tutorials/seepage/rectangularDamDarcy", "darcyDam");
    c.append("system/blockParticlesDict", "dp 0.5;");
    c.append("system/controlDict", "endTime 120;\nwriteInterval 10;\nlogInterval 10000;");
    ASSERT_TRUE(c.runs({"seepPotentialFoam", "blockParticles", "seepSphFoam"})); // for referenceError

    const double charny = 0.1 * (10.0 * 10.0 - 2.0 * 2.0) / (2.0 * 5.0);
    ASSERT_DOUBLE_EQ(charny, 0.96);
    // Steady from about 50 s on (the discharge settles within 1 % by then); means over 70-120 s.
    const auto sections = CaseRun::readTable(c.dir() / "postProcessing/sectionFlow/0/sectionFlow.dat");
    const double q1 = CaseRun::mean(sections, 1, 70.0, 120.0);
    const double q2 = CaseRun::mean(sections, 2, 70.0, 120.0);
    const double q3 = CaseRun::mean(sections, 3, 70.0, 120.0);
    // Steady: the same discharge through x = 1, 2.5 and 4 m, to the 2 % that a 50 s mean of the
    // sampled sections fluctuates by at this resolution.
    EXPECT_NEAR(q1, q2, 0.02 * charny);
    EXPECT_NEAR(q3, q2, 0.02 * charny);
    // Tolerance 5 % of Charny: the buffers lose up to 3 % of the head across their interface
    // (soil column test) and the 50 s mean carries about 2 % of sampling noise. Measured on
    // 2026-12-14: +0.3 % (docs/accuracy.md: the convergence with dp).
    EXPECT_NEAR((q1 + q2 + q3) / 3.0, charny, 0.05 * charny);

    // Inflow equals outflow at steady state: particle volumes counted at the inlet and outlet
    // planes, whose 50 s means carry about a particle volume (0.25 m2) per 10 s of granularity
    // and the noise of the buffers' exchanges: within 5 % of the discharge (measured 1 %).
    const auto flow = CaseRun::readTable(c.dir() / "postProcessing/flowRate/0/flowRate.dat");
    EXPECT_NEAR(CaseRun::mean(flow, 1, 70.0, 120.0), CaseRun::mean(flow, 2, 70.0, 120.0), 0.05 * charny);

    // Exit point: the surface at the last column inside the dam stands above the tail water by
    // more than one particle spacing.
    const auto surface = CaseRun::readTable(c.dir() / "postProcessing/freeSurface/120/freeSurface.xy");
    double exitHeight = -1.0;
    for (const auto& row : surface)
        if (row[0] < 5.0) exitHeight = row[1];
    EXPECT_GT(exitHeight, 2.0 + 0.5);

    // The surface against seepPotentialFoam's (referenceError, 90-120 s mean): RMS over the dam's
    // width within dp/2 = 0.25 m, the resolution of a Shepard-sum surface. Measured 0.13 m.
    const auto distance = CaseRun::readTable(c.dir() / "postProcessing/referenceError/0/referenceError.dat");
    EXPECT_LT(CaseRun::mean(distance, 1, 90.0, 120.0), 0.25);

    // No water through the base or out of the domain.
    EXPECT_TRUE(c.nothingLost());

    // The water balance closes: every particle that crossed a plane carried its own volume into
    // both the domain's water and the counters, and none left otherwise (nothingLost), so the
    // imbalance is rounding only: 1e-9 of the 120 s inflow (about 110 m2 of ~450 particles'
    // volumes summed in double, each sum exact to 1e-16 relative). The dam fills from dry: the
    // domain gained water.
    const auto balance = CaseRun::readTable(c.dir() / "postProcessing/waterBalance/0/waterBalance.dat");
    ASSERT_FALSE(balance.empty());
    const auto& last = balance.back();
    EXPECT_NEAR(last[0], 120.0, 1e-9);
    EXPECT_GT(last[2], 50.0); // inflow since the start [m2]
    for (const auto& row : balance) EXPECT_NEAR(row[4], 0.0, 1e-9 * last[2]) << "at t = " << row[0];
    EXPECT_GT(last[1], balance.front()[1]);
}
