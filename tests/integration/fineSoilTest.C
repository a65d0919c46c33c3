// Fine sand (tutorials/seepage/fineSoilColumn: D50 = 0.2 mm, i = 1 over L = 0.5 m): the drag
// decay rate nu/k = 7500 1/s limits an explicit step to 6.7e-5 s, 5.6 times below the CFL step.
// Integrated exactly per particle (dragIntegration exact) the run is stable at the CFL step and
// gives the explicit scheme's answer.
// Figures quoted below as measured come from the symplectic time integration, the default until
// 2026-12-14; the test passes with Verlet, the default since (docs/accuracy.md).
#include "CaseRun.H"
#include "DragLaw.H"

using namespace seep;
using namespace seep::test;

namespace {

long steps(const CaseRun& c)
{
    const std::string end = c.lastLogLine("seepSphFoam", "End of run");
    return std::stol(end.substr(end.find("after ") + 6));
}

double discharge(const CaseRun& c) // mean of the three sections over 0.5-1 s (settled: 4 time constants)
{
    const auto q = CaseRun::readTable(c.dir() / "postProcessing/discharge/0/sectionFlow.dat");
    return (CaseRun::mean(q, 1, 0.5, 1.0) + CaseRun::mean(q, 2, 0.5, 1.0) + CaseRun::mean(q, 3, 0.5, 1.0)) / 3.0;
}

} // namespace

TEST(FineSoil, ExactDragAtTheCflStepMatchesExplicit)
{
    CaseRun exact("tutorials/seepage/fineSoilColumn", "fineSoilExact");
    ASSERT_TRUE(exact.runs({"blockParticles", "seepSphFoam"}));
    CaseRun explicitDrag("tutorials/seepage/fineSoilColumn", "fineSoilExplicit");
    explicitDrag.append("system/sphSchemes", "timeIntegration symplectic;\ndragIntegration explicit;");
    ASSERT_TRUE(explicitDrag.runs({"blockParticles", "seepSphFoam"}));

    // The exact run takes the CFL step, 0.2 h / c0 with h = 1.5 dp (3.75e-4 s: 2667 steps for 1 s,
    // 10 % more allowed for the writes' shortened steps); the explicit one the drag limit's
    // 0.5 k / nu = 6.7e-5 s, 5.6 times smaller (measured 2740 and 15210 steps).
    const double cflSteps = 1.0 / (0.2 * 1.5 * 0.05 / 40.0);
    EXPECT_LT(steps(exact), 1.1 * cflSteps);
    EXPECT_GT(steps(explicitDrag), 4 * steps(exact));
    EXPECT_NE(exact.log("seepSphFoam").find("limited by courant"), std::string::npos);
    EXPECT_NE(explicitDrag.log("seepSphFoam").find("limited by drag"), std::string::npos);

    // Same steady discharge: the two differ only in how the drag decays within a step, and at a
    // steady state both balance a = lambda v exactly. Tolerance 0.5 %, the section sampling's noise
    // over 0.5 s (measured difference 0.04 %).
    const double qExact = discharge(exact), qExplicit = discharge(explicitDrag);
    EXPECT_NEAR(qExact, qExplicit, 0.005 * qExplicit);

    // Against the analytic Ergun balance (Kozeny-Carman k, q = 1.30e-3 m2/s). The exact run is
    // 2.8 % low (measured 2026-12-24, Verlet; 3.2 % on 2026-12-15, 6.2 % before that day's buffers):
    // the head lost at the short column's ends (L/h = 6.7) and the lattice's short kernel gradient
    // (0.9 %; the 2 m SoilColumn, L/h = 27, is within 1.8 %). Bound 15 %.
    const double k = kozenyCarman(0.5, 2e-4);
    const DragCoefficients drag{1e-3 / k, ergunBeta(k, 0.5)};
    const double expected = 1.0 * balancedDarcySpeed(drag, 1000.0, 1000.0 * 9.81 * 1.0);
    EXPECT_NEAR(expected, 1.30e-3, 0.01e-3);
    EXPECT_NEAR(qExact, expected, 0.15 * expected);
    for (const CaseRun* c : {&exact, &explicitDrag}) EXPECT_TRUE(c->nothingLost());
}
