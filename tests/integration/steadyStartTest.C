// The Darcy dam (tutorials/seepage/rectangularDamDarcy) at dp = 0.5 m started from the steady
// state of seepPotentialFoam: the water inside the dam is the steady solution's (under its free
// surface, with its pore pressure and Darcy velocity), so the run is steady from the first step.
// Started dry, the same run needs about 45 s before its surface is within 0.2 m (RMS) of the
// reference (measured 2026-12-13: RMS 4.9 m at 5 s, 1.24 m at 20 s, 0.18 m at 45 s).
// Figures quoted below as measured come from the symplectic time integration, the default until
// 2026-12-14; the test passes with Verlet, the default since (docs/accuracy.md).
#include "CaseRun.H"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

using namespace seep;
using namespace seep::test;

namespace {

// RMS distance of an SPH surface from the reference over the inside of the dam (0.25..4.75 m).
double rmsFromReference(const std::vector<std::vector<double>>& sph, const std::vector<std::vector<double>>& ref)
{
    double sum = 0.0;
    int n = 0;
    for (const auto& row : sph)
    {
        if (row[0] < 0.25 || row[0] > 4.75) continue;
        for (std::size_t k = 1; k < ref.size(); ++k)
            if (ref[k][0] >= row[0])
            {
                const double a = (row[0] - ref[k - 1][0]) / (ref[k][0] - ref[k - 1][0]);
                const double d = row[1] - ((1 - a) * ref[k - 1][1] + a * ref[k][1]);
                sum += d * d;
                ++n;
                break;
            }
    }
    EXPECT_GT(n, 10) << "the SPH surface does not cover the dam";
    return n ? std::sqrt(sum / n) : std::nan("");
}

} // namespace

TEST(DarcyDamFromSteadyState, SteadyFromTheStart)
{
    CaseRun c("tutorials/seepage/rectangularDamDarcy", "darcyDamFromSteadyState");
    c.append("system/blockParticlesDict", "dp 0.5;");
    c.append("system/controlDict", "endTime 20;\nwriteInterval 10;\nlogInterval 10000;");
    c.replace("system/blockParticlesDict", "    dam\n    {\n        type    soil;",
              "    damWater\n    {\n        type    fluid;\n        box     (0 0) ($damWidth $damHeight);\n"
              "        surface seepPotentialFoam;\n    }\n    dam\n    {\n        type    soil;");
    // blockParticles needs the steady solution first, and says so
    ASSERT_NE(c.run("blockParticles"), 0);
    EXPECT_NE(c.log("blockParticles").find("run seepPotentialFoam first"), std::string::npos);
    ASSERT_TRUE(c.runs({"seepPotentialFoam", "blockParticles", "seepSphFoam"}));

    // Discharge through the dam from the start: 0-20 s mean of the three sections within 5 % of
    // Charny's 0.96 m2/s (the tolerance of DarcyDam). Measured 0.977 (the dry start's 0.954 is as
    // close only because its filling surge overshoots at x = 1 m: the surface test below is the
    // one that tells the two starts apart).
    const auto sections = CaseRun::readTable(c.dir() / "postProcessing/sectionFlow/0/sectionFlow.dat");
    const double q = (CaseRun::mean(sections, 1, 0.0, 20.0) + CaseRun::mean(sections, 2, 0.0, 20.0) +
                      CaseRun::mean(sections, 3, 0.0, 20.0)) /
                     3.0;
    EXPECT_NEAR(q, 0.96, 0.05 * 0.96);

    // The surface stays on the reference: RMS within dp/2 = 0.25 m (a Shepard-sum surface is
    // resolved to half a particle spacing) at 10 and 20 s. Measured 0.057 and 0.050 m; the dry
    // start is 3.0 and 1.24 m off at those times.
    const auto ref = CaseRun::readTable(c.dir() / "postProcessing/seepPotentialFoam/freeSurface.xy");
    for (const char* t : {"10", "20"})
        EXPECT_LT(
            rmsFromReference(CaseRun::readTable(c.dir() / "postProcessing/freeSurface" / t / "freeSurface.xy"), ref),
            0.25)
            << "at t = " << t << " s";
    EXPECT_TRUE(c.nothingLost());
}

// stopAt steadyState (RunControls.H, seepSphFoam's SteadyState.H) on the same dam at dp = 1 m from
// the steady state: the run must stop itself well before endTime, write the time it stopped at,
// and by then carry Charny's discharge within the 5 % of DarcyDam at the three sections the
// criterion watches (it only requires them to agree and to have stopped changing).
TEST(DarcyDamFromSteadyState, StopsWhenSteady)
{
    CaseRun c("tutorials/seepage/rectangularDamDarcy", "darcyDamStopsWhenSteady");
    c.append("system/blockParticlesDict", "dp 1;");
    c.append("system/controlDict", "endTime 300;\nwriteInterval 100;\nlogInterval 100000;\nstopAt steadyState;\n"
                                   "steadyState { interval 5; discharge 0.03; surface 0.1; checks 2; }");
    c.replace("system/blockParticlesDict", "    dam\n    {\n        type    soil;",
              "    damWater\n    {\n        type    fluid;\n        box     (0 0) ($damWidth $damHeight);\n"
              "        surface seepPotentialFoam;\n    }\n    dam\n    {\n        type    soil;");
    ASSERT_TRUE(c.runs({"seepPotentialFoam", "blockParticles", "seepSphFoam"}));

    const std::string reached = c.lastLogLine("seepSphFoam", "Steady state reached at Time = ");
    ASSERT_FALSE(reached.empty()) << "the run did not stop at a steady state";
    const double stop = std::stod(reached.substr(reached.find('=') + 1));
    EXPECT_LT(stop, 150.0);
    std::ostringstream name;
    name << std::setprecision(6) << stop; // the case's timePrecision
    EXPECT_TRUE(fs::exists(c.dir() / name.str() / "positions")) << "t = " << stop;

    const std::string check = c.lastLogLine("seepSphFoam", "Steady-state check at Time = ");
    std::istringstream in(check.substr(check.find("discharge") + 9));
    const double charny = 0.1 * (10.0 * 10.0 - 2.0 * 2.0) / (2.0 * 5.0);
    for (int k = 0; k < 3; ++k)
    {
        double q = 0.0;
        in >> q;
        EXPECT_NEAR(q, charny, 0.05 * charny) << check;
    }
    EXPECT_TRUE(c.nothingLost());
}

// Started dry, the same dam at dp = 1 m with stopAt steadyState (surface 0.1 m): the run must stop
// only once its surface is within the tolerance of where it settles (the criterion estimates the
// distance still to go from its last changes, SteadyApproach.H), not once it merely moves less
// than that in an interval: a dry dam approaches slowly, and its change in 5 s is about half the
// distance it still has to go. Where it settles: the mean surface over 150-250 s of the same run
// continued to 250 s (no stop). Measured on 2026-12-23: stop at 65 s, 0.032 m RMS from the settled
// surface. Here the change alone (the criterion before) would have stopped it at 50 s, 0.064 m from
// it, also within the tolerance: on this dam the sections' spread holds a filling run back too; the
// difference shows on a slow approach (postProcessingTests: SteadyApproach).
TEST(DarcyDamFromADryStart, StopsOnlyWhenWithinTheToleranceOfItsSteadySurface)
{
    const auto makeCase = [](const std::string& name, bool stop) {
        auto c = std::make_unique<CaseRun>("tutorials/seepage/rectangularDamDarcy", name);
        c->append("system/blockParticlesDict", "dp 1;");
        std::string controls =
            "writeInterval 500;\nlogInterval 100000;\n"
            "functions { surface { type freeSurface; writeInterval 5; xRange (0 5); spacing 0.25; } }\n";
        controls += stop ? "endTime 300;\nstopAt steadyState;\n"
                           "steadyState { interval 5; discharge 0.03; surface 0.1; checks 2; }\n"
                         : "endTime 250;\n";
        c->append("system/controlDict", controls);
        return c;
    };
    const auto stopping = makeCase("darcyDamDryStops", true), settling = makeCase("darcyDamDrySettles", false);
    ASSERT_TRUE(stopping->runs({"seepPotentialFoam", "blockParticles", "seepSphFoam"}));
    ASSERT_TRUE(settling->runs({"seepPotentialFoam", "blockParticles", "seepSphFoam"}));

    const std::string reached = stopping->lastLogLine("seepSphFoam", "Steady state reached at Time = ");
    ASSERT_FALSE(reached.empty()) << "the dry run did not stop at a steady state";
    const double stop = std::stod(reached.substr(reached.find('=') + 1));
    EXPECT_LT(stop, 150.0);

    // the surfaces written by the function object, by time
    const auto surfaces = [](const CaseRun& c) {
        std::vector<std::pair<double, std::vector<std::vector<double>>>> s;
        for (const auto& [t, dir] : CaseRun::writtenTimes(c.dir() / "postProcessing/surface"))
            s.emplace_back(t, CaseRun::readTable(dir / "freeSurface.xy"));
        return s;
    };
    const auto late = surfaces(*settling);
    std::vector<std::vector<double>> settled;
    int n = 0;
    for (const auto& [t, rows] : late)
    {
        if (t < 150.0) continue;
        if (settled.empty()) settled.assign(rows.size(), {0.0, 0.0});
        ASSERT_EQ(rows.size(), settled.size());
        for (std::size_t k = 0; k < rows.size(); ++k)
        {
            settled[k][0] = rows[k][0];
            settled[k][1] += rows[k][1];
        }
        ++n;
    }
    ASSERT_GE(n, 15);
    for (auto& row : settled) row[1] /= n;
    const auto atStop = surfaces(*stopping).back(); // the check that stopped the run
    EXPECT_NEAR(atStop.first, stop, 0.1);
    const double distance = rmsFromReference(atStop.second, settled);
    std::cout << "dry start stopped at " << stop << " s, " << distance << " m RMS from its settled surface\n";
    EXPECT_LE(distance, 0.1);
    EXPECT_TRUE(stopping->nothingLost());
}
