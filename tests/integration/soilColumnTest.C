// Horizontal soil column in a closed conduit (tests/integration/cases/soilColumn): soil of length
// L = 2 m between an inlet holding the head H1 = 1.5 m and an outlet holding H2 = 1 m. The flow
// is 1-D and uniform, so the Darcy velocity must balance the drag law at the gradient
// i = (H1 - H2)/L = 0.25 (docs/model.md section 4).
// Figures quoted below as measured come from the symplectic time integration, the default until
// 2026-12-14; the test passes with Verlet, the default since (docs/accuracy.md). The bedded
// column's (below, cases/beddedSoilColumn) were measured with Verlet.
#include "CaseRun.H"
#include "DragLaw.H"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <string>

using namespace seep;
using namespace seep::test;

namespace {

// Mean over t in [2, 6] s of the discharge through the three sections inside the soil.
double measuredDischarge(const CaseRun& c)
{
    const auto q = CaseRun::readTable(c.dir() / "postProcessing/discharge/0/sectionFlow.dat");
    return (CaseRun::mean(q, 1, 2.0, 6.0) + CaseRun::mean(q, 2, 2.0, 6.0) + CaseRun::mean(q, 3, 2.0, 6.0)) / 3.0;
}

// Tolerance 3 %: the water is compressible (density varies by rho g (H1 - H2)/(rho0 c0^2)
// = 1.2 % along the column at c0 = 20 m/s), and the sampled section flux fluctuates by about 4 %
// from one 1 s mean to the next, so by about 2 % over 4 s. (It was 5 % while the head was lost
// across the soil's faces.) Measured on 2026-12-24 (Verlet): Ergun -1.6 %, Darcy -1.8 %, the
// kernel's short gradient on the lattice (a head gradient drove 0.9 % less Darcy flow) and the
// compressibility; later that day, the kernel gradient divided by its lattice moment (Kernel.H):
// Ergun -1.3 %, Darcy -0.6 %; on 2026-12-15 -1.3 % and +0.6 % with the buffers holding the water's own
// gradient in front of them, which had covered the head the density diffusion lost at the
// soil's faces (docs/stability.md, "The open inlet"); 2026-12-14, before the buffers' and the
// walls' soil fixes: -2.5 % and -4.2 % (sectionFlow from the particles' volumes and velocities;
// delta 0.05).
constexpr double tolerance = 0.03;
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

// A bedded Darcy soil in the same conduit (tests/integration/cases/beddedSoilColumn): K1 = 0.05 m/s
// along the bedding, K2 = K1/4 across it, the bedding at theta from +x. The conductivity tensor
// is K = R diag(K1, K2) R^T (the inverse of the drag's mu k^-1 / (rho g)):
//   K_xx = K1 cos^2 + K2 sin^2,  K_yy = K1 sin^2 + K2 cos^2,  K_xy = (K1 - K2) sin cos.
// Between the walls the flow is horizontal, q_y = -(K_xy h_x + K_yy h_y) = 0, so a transverse
// gradient h_y = -(K_xy / K_yy) h_x develops and
//   q_x = -(K_xx h_x + K_xy h_y) = (K_xx - K_xy^2 / K_yy) j,  j = -h_x,
//   K_xx - K_xy^2 / K_yy = det K / K_yy = K1 K2 / (K1 sin^2 + K2 cos^2) = K_eff,
// the confined column's discharge q = K_eff j b (b = 1 m). Its head h = H1 - j (x - s y) + const,
// s = K_xy / K_yy, is uniform along the lines x - s y = const: the soil's faces are drawn along
// two of them, L = 2 m apart, so that the free water's uniform head on each face is this
// solution's and j = (H1 - H2) / L = i. (With vertical faces it is not: the head must then turn
// from uniform on the face to the tilted interior over a length of order b, and a finite-element
// solution of the rectangle L = 2 b gives a discharge 13.2 % above K_eff i b at 30 degrees.) The
// soil's Shepard sum S falls off across its faces, along x - s y too, and the same solution
// holds through that fringe: curl grad h = 0 asks r_xx dS/dy = r_xy dS/dx of S(x - s y), with
// r = K^-1, which is s = -r_xy / r_xx = K_xy / K_yy.
namespace {

struct Bedding
{
    double degrees;
    double sinT() const { return std::sin(degrees * M_PI / 180.0); }
    double cosT() const { return std::cos(degrees * M_PI / 180.0); }
};

constexpr double alongK = 0.05, anisotropy = 0.25;
// the case's soil, whose faces are those of 30 degrees; replaced for the other angles
const std::string casePolygon = "polygon ((0.128846 0) (2.12885 0) (2.87115 1) (0.871154 1) (0.128846 0));";

double effectiveK(const Bedding& b)
{
    const double K1 = alongK, K2 = anisotropy * alongK;
    return K1 * K2 / (K1 * b.sinT() * b.sinT() + K2 * b.cosT() * b.cosT());
}

// s = K_xy / K_yy: the slope dx/dy of the equipotentials (and of the soil's faces)
double faceSlope(const Bedding& b)
{
    const double K1 = alongK, K2 = anisotropy * alongK;
    return (K1 - K2) * b.sinT() * b.cosT() / (K1 * b.sinT() * b.sinT() + K2 * b.cosT() * b.cosT());
}

// The bedded column at b's angle, its faces through (0.5, 0.5) and (2.5, 0.5) along the
// equipotentials.
void setBedding(const CaseRun& c, const Bedding& b)
{
    std::ostringstream zone, polygon;
    zone << "zones { column { dragLaw Darcy; K " << alongK << "; porosity 0.5; anisotropy " << anisotropy
         << "; beddingAngle " << b.degrees << "; } }";
    c.append("constant/porousProperties", zone.str());
    const double half = 0.5 * faceSlope(b);
    polygon << std::setprecision(6) << "polygon ((" << 0.5 - half << " 0) (" << 2.5 - half << " 0) (" << 2.5 + half
            << " 1) (" << 0.5 + half << " 1) (" << 0.5 - half << " 0));";
    if (polygon.str() != casePolygon) c.replace("system/blockParticlesDict", casePolygon, polygon.str());
}

} // namespace

// Tolerances: the discharge's as the isotropic columns' above (measured 2026-12-24: -1.5 % at 0
// degrees, -1.3 % at 90, -2.2 % at 30, and with the kernel gradient over its lattice moment
// -0.8, -1.4 and -0.7 %; on 2026-12-15 +1.3, +1.4 and -0.1 % with the buffers
// that followed the water's own gradient, before them -3.7, -2.4 and -1.2 %). The transverse head difference between y
// = 0.2 and 0.8 at x = 1.5, s i 0.6 m = 0.111 m at 30 degrees, is taken against the 0 degrees run's: the probes' total
// head y + p/(rho0 g) falls by 0.042 m over those 0.6 m in the column's uniform flow whatever the bedding (0.018 m of
// it the water's compressibility: the weight is rho g, rho/rho0 - 1 = 3 % at c0 = 20 m/s), the same at 0 and 90 degrees
// to 0.002 m. 10 % of 0.111 m is allowed for what is left: the density diffusion's flux across the conduit (4 % low at
// this delta, sphSchemes) and the 4 s mean's scatter (1 %); measured -2.0 % on 2026-12-24 (0.1091 m, -1.6 % with the
// lattice moment: 0.1095 m; -0.4 % on
// 2026-12-15, -4.3 % before the buffers of that day).
TEST(SoilColumn, BeddedDarcyDischargeIsTheConfinedColumns)
{
    EXPECT_NEAR(faceSlope({30.0}), 0.74231, 1e-5);
    EXPECT_NEAR(effectiveK({30.0}) / alongK, 4.0 / 7.0, 1e-12); // 1 / (sin^2 / a + cos^2), a = 1/4
    double transverse0 = 0.0;
    for (const Bedding b : {Bedding{0.0}, Bedding{90.0}, Bedding{30.0}})
    {
        CaseRun c("tests/integration/cases/beddedSoilColumn", "soilColumnBedded" + std::to_string(int(b.degrees)));
        setBedding(c, b);
        ASSERT_TRUE(c.runs({"blockParticles", "seepSphFoam"}));
        const double expected = effectiveK(b) * i * height;
        const double q = measuredDischarge(c);
        EXPECT_NEAR(q, expected, tolerance * expected) << "bedding " << b.degrees << " degrees";
        const auto h = CaseRun::readTable(c.dir() / "postProcessing/head/0/h");
        const double transverse = CaseRun::mean(h, 2, 2.0, 6.0) - CaseRun::mean(h, 1, 2.0, 6.0);
        if (b.degrees == 0.0) transverse0 = transverse;
        const double expectedTransverse = faceSlope(b) * i * 0.6, allowed = 0.1 * faceSlope({30.0}) * i * 0.6;
        EXPECT_NEAR(transverse - transverse0, expectedTransverse, allowed) << "bedding " << b.degrees << " degrees";
        std::printf("bedding %g degrees: q %.5g m2/s against K_eff i b %.5g (%+.1f %%); transverse head %.4f m "
                    "against %.4f m\n",
                    b.degrees, q, expected, 100.0 * (q / expected - 1.0), transverse - transverse0, expectedTransverse);
    }
}
