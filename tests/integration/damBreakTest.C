// Dam break (tutorials/damBreak at dp = 0.05 m): a water column of width a = 1 m and height
// H = 2a collapses in a tank 4 m wide, and the surge hits the far wall at t = 0.75 s. Checked:
// the front against Martin and Moyce's (1952) measurements, no water through a wall, the density
// within the band an impact can reach, and no energy created.
// Figures quoted below as measured come from the symplectic time integration, the default until
// 2026-12-14; the test passes with Verlet, the default since (docs/accuracy.md).
#include "CaseRun.H"

#include <algorithm>
#include <cmath>

using namespace seep;
using namespace seep::test;

namespace {

struct State
{
    double time;
    std::vector<Vector3> x, v;
    std::vector<double> rho, mass;
    std::vector<long> type;
};

std::vector<State> writtenStates(const fs::path& dir)
{
    std::vector<State> out;
    for (const auto& e : fs::directory_iterator(dir))
    {
        if (!fs::exists(e.path() / "positions")) continue;
        State s;
        s.time = std::stod(e.path().filename().string());
        s.x = readVectorField(e.path() / "positions");
        s.v = readVectorField(e.path() / "U");
        s.rho = readScalarField(e.path() / "rho");
        s.mass = readScalarField(e.path() / "mass");
        s.type = readLabelField(e.path() / "type");
        out.push_back(std::move(s));
    }
    std::sort(out.begin(), out.end(), [](const State& a, const State& b) { return a.time < b.time; });
    return out;
}

double interpolate(const std::vector<std::vector<double>>& table, double x)
{
    for (std::size_t k = 1; k < table.size(); ++k)
        if (table[k][0] >= x)
        {
            const double a = (x - table[k - 1][0]) / (table[k][0] - table[k - 1][0]);
            return (1 - a) * table[k - 1][1] + a * table[k][1];
        }
    return table.back()[1];
}

} // namespace

namespace {

// The checks of the dam break with `schemes` appended to its system/sphSchemes.
void checkDamBreak(const std::string& name, const std::string& schemes, bool shifting)
{
    const double dp = 0.05, a = 1.0, H = 2.0, g = 9.81, c0 = 50.0, rho0 = 1000.0;
    CaseRun c("tutorials/damBreak", name);
    c.append("system/blockParticlesDict", "dp 0.05;");
    if (!schemes.empty()) c.append("system/sphSchemes", schemes);
    ASSERT_TRUE(c.runs({"blockParticles", "seepSphFoam"}));
    // the solver says whether it shifts (and so that it read the entry)
    EXPECT_EQ(c.lastLogLine("seepSphFoam", "Particle shifting:").empty(), !shifting);
    const auto states = writtenStates(c.dir());
    ASSERT_GE(states.size(), 30u);
    const auto mm = CaseRun::readTable(fs::path(SEEPSPH_SOURCE_DIR) / "tutorials/damBreak/martinMoyce.dat");

    double E0 = 0.0;
    for (const State& s : states)
    {
        const double T = s.time * std::sqrt(2.0 * g / a);
        double front = 0.0, E = 0.0, densityDeviation = 0.0;
        for (std::size_t i = 0; i < s.x.size(); ++i)
        {
            if (s.type[i] != 0) continue;
            if (s.x[i][1] < 2.0 * dp) front = std::max(front, s.x[i][0] + 0.5 * dp);
            E += s.mass[i] * (0.5 * (s.v[i][0] * s.v[i][0] + s.v[i][1] * s.v[i][1]) + g * s.x[i][1]);
            densityDeviation = std::max(densityDeviation, std::abs(s.rho[i] / rho0 - 1.0));
            // inside the tank [0, 4] x [0, 3]: nothing through a wall
            ASSERT_TRUE(s.x[i][0] > 0.0 && s.x[i][0] < 4.0 && s.x[i][1] > 0.0 && s.x[i][1] < 3.0)
                << "particle " << i << " at (" << s.x[i][0] << ", " << s.x[i][1] << ") at t = " << s.time;
        }
        if (s.time == 0.0) E0 = E;
        // Front, before it reaches the far wall (x/a = 4 at T = 3.3): at least the measured one
        // less 5 % (the two sizes of Martin and Moyce's n^2 = 2 series differ by about 4 %), at most
        // 20 % ahead of it (the experiment's gate took a finite time to lift: computations without
        // it run 5-15 % ahead), and never past Ritter's frictionless front x/a = 1 + 2T.
        // Measured on 2026-12-14: +12 % at T = 0.89, +15 % at 1.33, +11 % at 2.21, +9 % at 2.66.
        if (T >= 0.8 && T <= 3.0)
        {
            const double measured = interpolate(mm, T);
            EXPECT_GE(front / a, 0.95 * measured) << "T = " << T;
            EXPECT_LE(front / a, 1.20 * measured) << "T = " << T;
            EXPECT_LE(front / a, 1.0 + 2.0 * T) << "T = " << T;
        }
        // Density: hydrostatic compression g H / c0^2 plus at most the water-hammer pressure of the
        // fastest water, rho c0 u with u = 2 sqrt(g H) (Ritter's front speed), i.e. u / c0:
        // 0.8 % + 17.7 % = 18.5 % of rho0 either way.
        EXPECT_LT(densityDeviation, g * H / (c0 * c0) + 2.0 * std::sqrt(g * H) / c0) << "t = " << s.time;
        // Energy: kinetic plus potential cannot grow beyond the start's, except by the elastic
        // energy the hydrostatic compression stored (p^2 / (2 rho0 c0^2) integrated: about
        // g H / (3 c0^2) = 0.26 % of the potential energy), taken as 1 %.
        EXPECT_LE(E, 1.01 * E0) << "t = " << s.time;
    }
    // Nothing lost or removed; the walls' pressure keeps all but a few of the sheet running up the
    // far wall out by itself, and WallContact.H puts those back: at most 1 % of the 800 particles
    // (measured 1 on 2026-12-14).
    const std::string counts = c.lastLogLine("seepSphFoam", "Buffers:");
    EXPECT_NE(counts.find("left the domain 0  into walls 0  kept out of walls "), std::string::npos) << counts;
    EXPECT_LE(std::stol(counts.substr(counts.rfind(' ') + 1)), 8) << counts;
}

} // namespace

TEST(DamBreak, FrontWallsDensityAndEnergy) { checkDamBreak("damBreak", "", false); }

// Particle shifting (terms/ParticleShifting.H) on the violent flow it is most often used for: the
// same bounds hold (a splash's surface particles do not shift; a shift that would end in a wall is
// dropped).
TEST(DamBreak, FrontWallsDensityAndEnergyWithParticleShifting)
{
    checkDamBreak("damBreakShifting", "particleShifting { coefficient 1; }", true);
}
