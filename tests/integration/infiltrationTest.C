// A 1 m layer of water released onto 2 m of dry soil (tutorials/seepage/infiltration, Darcy
// K = 0.1 m/s, dp = 0.05 m). Without capillarity the wetted soil is saturated down to a sharp
// front at depth z below the surface, and the layer's depth is h = h0 - z (the model's water keeps
// its free-water spacing in the soil), so Darcy's law over the wetted length gives
//     dz/dt = K (h + z) / z = K h0 / z,   z = sqrt(2 K h0 t)   (until z = h0 at 5 s),
// and the pressure in the wetted soil is linear from rho g h at the surface to 0 at the front:
//     p(d) = rho g h (1 - d / z)   at depth d < z.
// Figures quoted below as measured come from the symplectic time integration, the default until
// 2026-12-14; the test passes with Verlet, the default since (docs/accuracy.md).
#include "CaseRun.H"

#include <cmath>

using namespace seep;
using namespace seep::test;

TEST(Infiltration, FrontAndPressureFollowDarcy)
{
    const double dp = 0.05, K = 0.1, h0 = 1.0, surface = 2.0, rho = 1000.0, g = 9.81;
    CaseRun c("tutorials/seepage/infiltration", "infiltration");
    ASSERT_TRUE(c.runs({"blockParticles", "seepSphFoam"}));

    // Front depth from the water's rest volume below the surface over the 1 m width, within dp/2
    // (a row of 20 particles crossing the surface moves it by dp). Measured: at most 0.016 m off
    // (0.5 s), 0.003 m or less from 1 s on.
    auto front = [&](const std::string& time) {
        const auto x = readVectorField(c.dir() / time / "positions");
        const auto type = readLabelField(c.dir() / time / "type");
        const auto mass = readScalarField(c.dir() / time / "mass");
        double volume = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i)
            if (type[i] == 0 && x[i][1] < surface) volume += mass[i] / rho;
        return volume / 1.0;
    };
    for (const char* t : {"0.5", "1", "2", "3", "4", "4.5"})
        EXPECT_NEAR(front(t), std::sqrt(2.0 * K * h0 * std::stod(t)), 0.5 * dp) << "t = " << t;
    EXPECT_NEAR(front("6"), h0, 0.5 * dp) << "all the water is in the soil after 5 s";

    // Pressure at 0.25 and 0.5 m depth while the front is at least a kernel support (3 dp) beyond
    // the probe and the layer is not yet gone (2 to 4.5 s): within rho g dp/2 = 245 Pa, the head of
    // half a spacing by which the surface and the front are located. Measured: within 28 Pa
    // (0.25 m) and 17 Pa (0.5 m).
    const auto p = CaseRun::readTable(c.dir() / "postProcessing/probes/0/p");
    const double depths[] = {0.25, 0.5};
    int checked = 0;
    for (const auto& row : p)
    {
        const double t = row[0];
        if (t < 2.0 || t > 4.5) continue;
        const double z = std::sqrt(2.0 * K * h0 * t), h = h0 - z;
        for (int k = 0; k < 2; ++k)
        {
            EXPECT_NEAR(row[std::size_t(k + 1)], rho * g * h * (1.0 - depths[k] / z), 0.5 * rho * g * dp)
                << "t = " << t << ", depth " << depths[k];
            ++checked;
        }
    }
    EXPECT_GT(checked, 50);
    EXPECT_TRUE(c.nothingLost());
}
