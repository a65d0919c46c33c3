// Horizontal soil column in a closed conduit (tests/integration/cases/soilColumn): soil of length
// L = 2 m between an inlet holding the head H1 = 1.5 m and an outlet holding H2 = 1 m. The flow
// is 1-D and uniform, so the Darcy velocity must balance the drag law at the gradient
// i = (H1 - H2)/L = 0.25 (docs/model.md section 4).
// Figures quoted below as measured come from the symplectic time integration, the default until
// 2026-12-14; the test passes with Verlet, the default since (docs/accuracy.md).
#include "CaseRun.H"
#include "DragLaw.H"

using namespace seep;
using namespace seep::test;

namespace {

// Mean over t in [2, 6] s of the discharge through the three sections inside the soil.
double measuredDischarge(const CaseRun& c)
{
    const auto q = CaseRun::readTable(c.dir() / "postProcessing/discharge/0/sectionFlow.dat");
    return (CaseRun::mean(q, 1, 2.0, 6.0) + CaseRun::mean(q, 2, 2.0, 6.0) + CaseRun::mean(q, 3, 2.0, 6.0)) / 3.0;
}

// Tolerance 5 %: the water is compressible (density varies by rho g (H1 - H2)/(rho0 c0^2)
// = 1.2 % along the column at c0 = 20 m/s), the buffers lose part of the head across their
// interface (2 to 3 % measured, see OpenBoundaryCondition.H), and the sampled section flux
// fluctuates by about 4 % from one 1 s mean to the next, so by about 2 % over 4 s.
// Measured on 2026-12-14: Ergun -2.5 %, Darcy -4.2 % (sectionFlow from the particles' volumes and
// velocities; delta 0.05).
constexpr double tolerance = 0.05;
constexpr double rho = 1000.0, g = 9.81, i = 0.25, height = 1.0;

} // namespace

TEST(SoilColumn, ErgunDischarge)
{
    CaseRun c("tests/integration/cases/soilColumn", "soilColumnErgun");
    ASSERT_TRUE(c.runs({"blockParticles", "seepSphFoam"}));
    // D50 = 10 mm, porosity 0.5: k = 3.33e-7 m2, beta = 700 1/m -> q = 0.0571 m2/s
    const double k = kozenyCarman(0.5, 0.01);
    const DragCoefficients drag{1e-3 / k, ergunBeta(k, 0.5)};
    const double expected = height * balancedDarcySpeed(drag, rho, rho * g * i);
    EXPECT_NEAR(expected, 0.0571, 0.0001);
    EXPECT_NEAR(measuredDischarge(c), expected, tolerance * expected);
}

TEST(SoilColumn, DarcyDischarge)
{
    CaseRun c("tests/integration/cases/soilColumn", "soilColumnDarcy");
    c.append("constant/porousProperties", "zones { column { dragLaw Darcy; K 0.05; porosity 0.5; } }");
    ASSERT_TRUE(c.runs({"blockParticles", "seepSphFoam"}));
    const double expected = 0.05 * i * height; // Darcy: q = K i b = 0.0125 m2/s
    EXPECT_NEAR(measuredDischarge(c), expected, tolerance * expected);
}
