// High head (tutorials/seepage/highHeadDam at dp = 1.5 m, ten particles across the dam): the Darcy
// dam three times larger, H1 = 30 m, H2 = 6 m, L = 15 m, so c0 = 175 m/s, the pressure reaches
// 294 kPa and the water's density varies by g H1 / c0^2 = 0.96 % over the depth. Started dry, as
// the paper's dam, and run for 240 s (the 10 m dam settles in about 50 s; the filling scales
// with L^2/(K H1), three times longer here).
// Figures quoted below as measured come from the symplectic time integration, the default until
// 2026-12-14; the test passes with Verlet, the default since (docs/accuracy.md).
#include "CaseRun.H"

#include <cmath>

using namespace seep;
using namespace seep::test;

TEST(HighHead, DamAt30MetresOfHead)
{
    const double dp = 1.5, H1 = 30.0, g = 9.81, c0 = 175.0, rho0 = 1000.0;
    CaseRun c("tutorials/seepage/highHeadDam", "highHeadDam");
    c.append("system/blockParticlesDict", "dp 1.5;");
    c.append("system/controlDict", "writeInterval 40;\nlogInterval 100000;");
    ASSERT_TRUE(c.runs({"seepPotentialFoam", "blockParticles", "seepSphFoam"}));

    // Density at every output within the hydrostatic range plus half of it again for the acoustic
    // ringing (1.44 %; measured 0.94 % at most).
    for (const char* t : {"40", "80", "120", "160", "200", "240"})
    {
        const auto rho = readScalarField(c.dir() / t / "rho");
        const auto type = readLabelField(c.dir() / t / "type");
        double deviation = 0.0;
        for (std::size_t i = 0; i < rho.size(); ++i)
            if (type[i] == 0) deviation = std::max(deviation, std::abs(rho[i] / rho0 - 1.0));
        EXPECT_LT(deviation, 1.5 * g * H1 / (c0 * c0)) << "t = " << t;
    }

    // Discharge over 200-240 s within 5 % of Charny's K (H1^2 - H2^2) / (2 L) = 2.88 m2/s, the
    // tolerance of DarcyDam at the same particles per dam width (measured +1.0 %), and the surface
    // within dp/2 (RMS, referenceError) of seepPotentialFoam's (measured 0.55 m; the 10 m dam at
    // dp = 0.5 m is 0.13 m off, 0.40 m scaled).
    const auto q = CaseRun::readTable(c.dir() / "postProcessing/sectionFlow/0/sectionFlow.dat");
    const double mean =
        (CaseRun::mean(q, 1, 200.0, 240.0) + CaseRun::mean(q, 2, 200.0, 240.0) + CaseRun::mean(q, 3, 200.0, 240.0)) /
        3.0;
    EXPECT_NEAR(mean, 2.88, 0.05 * 2.88);
    const auto distance = CaseRun::readTable(c.dir() / "postProcessing/referenceError/0/referenceError.dat");
    EXPECT_LT(CaseRun::mean(distance, 1, 200.0, 240.0), 0.5 * dp);
    EXPECT_TRUE(c.nothingLost());
}
