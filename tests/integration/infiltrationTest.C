// A 1 m layer of water released onto 2 m of dry soil (tutorials/seepage/infiltration, Darcy
// K = 0.1 m/s, porosity phi = 0.5, dp = 0.05 m). Without capillarity the wetted soil is saturated
// down to a sharp front at depth z below the surface; the water above it pushes through with the
// head h + z over the length z, and the layer falls by the water that fills the pores behind the
// front, h = h0 - phi z. Darcy's law over the wetted length and the pores' filling give
//     phi dz/dt = K (h + z) / z,   t(z) = (phi/K) (z/a - (h0/a^2) ln(1 + a z/h0)),  a = 1 - phi,
// until the layer is gone at z = h0/phi = 2 m (the soil's depth) at 6.14 s, and the pressure in
// the wetted soil is linear from rho g h at the surface to 0 at the front:
//     p(d) = rho g h (1 - d / z)   at depth d < z.
// With the paper's model (waterInSoil superficial: water keeps its free-water spacing in the soil,
// docs/model.md section 1) the soil holds 1/phi times too much water, h = h0 - z, and
//     dz/dt = K h0 / z,   z = sqrt(2 K h0 t)   (until z = h0 at 5 s).
#include "CaseRun.H"

#include <cmath>

using namespace seep;
using namespace seep::test;

namespace {

constexpr double dp = 0.05, K = 0.1, h0 = 1.0, phi = 0.5, surface = 2.0, rho = 1000.0, g = 9.81;

// The front depth of water that fills the pores (the description above), by bisection on t(z).
double poreFront(double t)
{
    const double a = 1.0 - phi;
    const auto time = [&](double z) { return phi / K * (z / a - h0 / (a * a) * std::log(1.0 + a * z / h0)); };
    double lo = 0.0, hi = h0 / phi;
    if (time(hi) <= t) return hi;
    for (int k = 0; k < 60; ++k) (time(0.5 * (lo + hi)) < t ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
}

// The rest volume m/rho0 of the water below (or at and above) the soil's surface, over the 1 m width.
double volumeOf(const CaseRun& c, const std::string& time, bool inSoil = true)
{
    const auto x = readVectorField(c.dir() / time / "positions");
    const auto type = readLabelField(c.dir() / time / "type");
    const auto mass = readScalarField(c.dir() / time / "mass");
    double volume = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (type[i] == 0 && (x[i][1] < surface) == inSoil) volume += mass[i] / rho;
    return volume / 1.0;
}
double volumeInSoil(const CaseRun& c, const std::string& time) { return volumeOf(c, time); }

// The probes at 0.25 and 0.5 m depth against p(d) = rho g h (1 - d/z) while the front is at least a
// kernel support beyond them and the layer is not yet gone (2 to 4.5 s), within rho g dp/2 = 245 Pa,
// the head of half a spacing by which the surface and the front are located; front(t) is z, layer(z) h.
template<class Front, class Layer>
void expectDarcyPressures(const CaseRun& c, const Front& front, const Layer& layer)
{
    const auto p = CaseRun::readTable(c.dir() / "postProcessing/probes/0/p");
    const double depths[] = {0.25, 0.5};
    int checked = 0;
    for (const auto& row : p)
    {
        const double t = row[0];
        if (t < 2.0 || t > 4.5) continue;
        const double z = front(t), h = layer(z);
        for (int k = 0; k < 2; ++k)
        {
            EXPECT_NEAR(row[std::size_t(k + 1)], rho * g * h * (1.0 - depths[k] / z), 0.5 * rho * g * dp)
                << "t = " << t << ", depth " << depths[k];
            ++checked;
        }
    }
    EXPECT_GT(checked, 50);
}

} // namespace

TEST(Infiltration, FrontAndPressureFollowDarcyAsThePoresFill)
{
    CaseRun c("tutorials/seepage/infiltration", "infiltration");
    ASSERT_TRUE(c.runs({"blockParticles", "seepSphFoam"}));

    // The layer as filled: its bottom rows lie within the soil's smoothed face (docs/model.md
    // section 1) and hold the water fraction there, a little below 1: within (1 - phi) dp/2, the
    // deficit of one row at the face's middle fraction. Measured on 2026-12-23: 0.9953 m.
    const double layer = volumeOf(c, "0", false) + volumeOf(c, "0");
    EXPECT_NEAR(layer, h0, 0.5 * (1.0 - phi) * dp);

    // Front depth from the water's rest volume in the soil over phi, within dp/2, the half
    // spacing by which a front is located. Measured on 2026-12-23: at most 0.009 m off from 0.5
    // to 5 s, 0.014 m at 6 s (the layer's last water).
    for (const char* t : {"0.5", "1", "2", "3", "4", "5", "6"})
        EXPECT_NEAR(volumeInSoil(c, t) / phi, poreFront(std::stod(t)), 0.5 * dp) << "t = " << t;
    // and the pores hold the whole layer once it is gone
    EXPECT_NEAR(volumeInSoil(c, "7"), layer, 1e-9 * layer) << "all the water is in the pores after 6.14 s";

    // Pressure: measured on 2026-12-23 within 82 Pa (0.25 m) and 148 Pa (0.5 m).
    expectDarcyPressures(c, poreFront, [](double z) { return h0 - phi * z; });
    EXPECT_TRUE(c.nothingLost());
}

// The paper's model on the same case: its own law, z = sqrt(2 K h0 t), kept as the check that
// `waterInSoil superficial` stays the model it was. Figures quoted as measured come from the
// symplectic time integration, the default until 2026-12-14; the test passes with Verlet.
TEST(Infiltration, ThePapersModelFillsTheSoilAsFreeWater)
{
    CaseRun c("tutorials/seepage/infiltration", "infiltrationSuperficial");
    c.append("constant/porousProperties", "waterInSoil superficial;");
    c.append("system/controlDict", "endTime 6;");
    ASSERT_TRUE(c.runs({"blockParticles", "seepSphFoam"}));

    // Front depth from the water's rest volume below the surface over the 1 m width, within dp/2
    // (a row of 20 particles crossing the surface moves it by dp). Measured: at most 0.016 m off
    // (0.5 s), 0.003 m or less from 1 s on.
    for (const char* t : {"0.5", "1", "2", "3", "4", "4.5"})
        EXPECT_NEAR(volumeInSoil(c, t), std::sqrt(2.0 * K * h0 * std::stod(t)), 0.5 * dp) << "t = " << t;
    EXPECT_NEAR(volumeInSoil(c, "6"), h0, 0.5 * dp) << "all the water is in the soil after 5 s";

    // Pressure: measured within 28 Pa (0.25 m) and 17 Pa (0.5 m).
    expectDarcyPressures(
        c, [](double t) { return std::sqrt(2.0 * K * h0 * t); }, [](double z) { return h0 - z; });
    EXPECT_TRUE(c.nothingLost());
}
