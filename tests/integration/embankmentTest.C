// Embankments and levees against seepPotentialFoam's finite element solution of the same
// dictionaries (the reference's own output, postProcessing/seepPotentialFoam/, read here: no number
// typed in): the homogeneous trapezoid, the zoned dam, the dam on a foundation with a cut-off, the
// levee under a flood.
#include "CaseRun.H"

#include <fstream>
#include <sstream>

#include "MeshSolutionFile.H"

using namespace seep;
using namespace seep::test;

namespace {

// The tutorial copied to `c`, at spacing dp (m) to endTime (s), each application run.
::testing::AssertionResult runsAt(const CaseRun& c, const std::string& dp, const std::string& endTime)
{
    c.append("system/blockParticlesDict", "dp " + dp + ";");
    c.append("system/controlDict", "endTime " + endTime + ";\nwriteInterval 20;");
    return c.runs({"seepPotentialFoam", "blockParticles", "seepSphFoam"});
}

// seepPotentialFoam's solution conserves water (to the solver's tolerance) and sends all of it
// into `drain`, none out of a seepage face.
void expectAllIntoTheDrain(const CaseRun& c, const std::string& drain)
{
    const double q = c.steadyValue("discharge");
    EXPECT_GT(q, 0.0);
    EXPECT_NEAR(c.steadyValue("imbalance"), 0.0, 1e-9 * q);
    EXPECT_NEAR(c.steadyValue("outflow." + drain), q, 1e-6 * q);
    EXPECT_NEAR(c.steadyValue("seepageFace"), 0.0, 1e-6 * q);
}

// The run's water balance closed to rounding at its end, no particle lost into a wall.
void expectBalanceClosed(const CaseRun& c)
{
    const auto b = CaseRun::readTable(c.dir() / "postProcessing/waterBalance/0/waterBalance.dat");
    ASSERT_FALSE(b.empty());
    EXPECT_LT(std::abs(b.back()[4]), 1e-9);
    EXPECT_TRUE(c.nothingLost());
}

// The total head of seepPotentialFoam's solution (head.vtu) at a point of the soil.
double referenceHead(const CaseRun& c, const Point2& x)
{
    const MeshSolution fe = readMeshSolutionFile(c.dir() / "postProcessing/seepPotentialFoam/head.vtu");
    return x[1] + fe.pressureHeadAt(x);
}

} // namespace

// The homogeneous trapezoidal embankment (tutorials/seepage/trapezoidalEmbankment: 4 m high, 2:1
// slopes, 2 m crest, reservoir 3.5 m, tail water 0.5 m, Darcy K = 1 m/s) at dp = 0.3 m for 80 s,
// against seepPotentialFoam's finite element solution of the same dictionaries (the reference's
// own output, postProcessing/seepPotentialFoam/, read here: no number typed in).
// Measured on 2026-12-15, dp = 0.4 / 0.2 m (means over 40-80 s): surface RMS 0.055 / 0.029 m,
// head RMS 0.085 / 0.071 m, discharge through the three sections -4.7 to -5.6 % / -3.4 %, inflow
// -2.9 / -2.9 % of the reference's 0.5481 m2/s (the reference converged: 0.5494, 0.5485, 0.5480,
// 0.5479 at elements of 0.4, 0.2, 0.1, 0.05 m). At dp = 0.4 the dam still fills slowly after 40 s
// (inflow above outflow by 3 %); run to 150 s both settle 4.2-4.8 % low. Re-measured after the
// walls' soil and the buffers' fixes (2026-12-15, dp = 0.4): surface 0.052 m, head 0.089 m,
// sections -7.0 to -7.2 %, inflow -5.1 % (docs/accuracy.md).
// Run at dp = 0.3 since 2026-12-24. Two thirds of the reference's outflow leaves through the
// seepage face (1.37 m up the downstream slope from the tail water), which SPH carries as a
// film of water a particle thick in the soil's kernel fringe, its pressure about rho g dp / 2
// where the face's is atmospheric: a head lost at the exit, first order in dp (the heads near the
// toe 0.3-0.5 m high at dp = 0.4, the discharge deficit -8.3 / -6.4 / -5.0 % at dp = 0.4 / 0.3 /
// 0.2 from a dry start, 40-80 s). Until then the inlet buffer's pressure, drifting with the
// water's own gradient in front of it, had held the reservoir's base 3 % above its level and the
// discharge 1.3 points higher (docs/stability.md, "The open inlet"); with the buffer at the
// reservoir's pressure the dp = 0.4 run no longer resolves the exit to the bound below.
TEST(Embankment, SeepageThroughSlopesMatchesTheFiniteElementReference)
{
    const double dp = 0.3, H1 = 3.5, H2 = 0.5;
    CaseRun c("tutorials/seepage/trapezoidalEmbankment", "embankment");
    ASSERT_TRUE(runsAt(c, "0.3", "80"));

    // The reference: every inflow leaves again (conserved to the solver's tolerance), through
    // the downstream slope above the tail water (its exit point) and into the tail water.
    const double q = c.steadyValue("discharge");
    EXPECT_NEAR(c.steadyValue("imbalance"), 0.0, 1e-9 * q);
    EXPECT_GT(c.steadyValue("seepageFace"), 0.0);
    EXPECT_LT(c.steadyValue("inflow.downstream"), 0.0); // the tail water receives
    // Dupuit's discharge through the 13.1 m from Casagrande's point (0.3 of the wetted upstream
    // slope, 7 m, in from where the reservoir meets it) to the downstream toe bounds it from below:
    // Dupuit ignores the seepage face, which shortens the path (K (H1^2 - H2^2) / (2 13.1) = 0.458).
    EXPECT_GT(q, 1.0 * (H1 * H1 - H2 * H2) / (2.0 * 13.1));

    // The run against it, means over 40-80 s (steady from about 35 s):
    const auto e = CaseRun::readTable(c.dir() / "postProcessing/referenceError/0/referenceError.dat");
    // free surface and pore pressure head within dp/2 RMS, as for the rectangular dam
    // (darcyDamTest.C: the lattice resolves the surface to half a spacing)
    EXPECT_LT(CaseRun::mean(e, 1, 40.0, 80.0), 0.5 * dp);
    EXPECT_LT(CaseRun::mean(e, 5, 40.0, 80.0), 0.5 * dp);
    // Discharge through the sections (x = 8, 10 and across the downstream slope) and the inflow:
    // within 7.5 % of the reference. Not the rectangular dam's 5 %: here the SPH discharge is low by
    // 4.7-5.6 % at dp = 0.4 and 3.4 % at dp = 0.2 (slowly converging; see the header and
    // docs/accuracy.md); 7.5 % is that error with a third of it again for the sections' noise.
    // On 2026-12-15 it read -7.0 to -7.2 % at dp = 0.4 (inflow -5.1 %): the soil's completion beside
    // the base removed a permeable skin (+3 % here) that had hidden part of the deficit, and the
    // buffers' fix gave back 1 % (docs/accuracy.md, "Trapezoidal embankment"). At dp = 0.3 on
    // 2026-12-24: sections -6.3 to -6.5 %, inflow -5.3 %, surface 0.035 m, head 0.081 m.
    const auto s = CaseRun::readTable(c.dir() / "postProcessing/sectionFlow/0/sectionFlow.dat");
    for (std::size_t k = 1; k <= 3; ++k) EXPECT_NEAR(CaseRun::mean(s, k, 40.0, 80.0), q, 0.075 * q) << "section " << k;
    const auto b = CaseRun::readTable(c.dir() / "postProcessing/waterBalance/0/waterBalance.dat");
    const auto at = [&](double t) {
        for (const auto& row : b)
            if (std::abs(row[0] - t) < 0.01) return row;
        ADD_FAILURE() << "no waterBalance row at t = " << t;
        return std::vector<double>(5, 0.0);
    };
    EXPECT_NEAR((at(80.0)[2] - at(40.0)[2]) / 40.0, q, 0.075 * q);
    expectBalanceClosed(c);
}

// tutorials/seepage/zonedDam (5 m high, 2:1 slopes, a core of K = 0.1 m/s between shells of
// 1 m/s, a toe drain under the downstream toe, reservoir 4.5 m, no tail water) at dp = 0.4 m for
// 40 s from seepPotentialFoam's steady state. The reference: water conserved, all of it into the
// drain (the drain keeps the surface off the downstream slope), the head below the reservoir's
// level at every probe. The run: it stays at the reference (surface and pore pressure head within
// dp/2 RMS, as for the homogeneous dam), the core holds the head (each probe's head, in the
// upstream shell, the core and the downstream shell, within dp/2 of the reference's), the
// discharge through a section in each zone and into the drain within 10 % (measured on
// 2026-12-15, means over 10-40 s: -4.5 to -7.1 %, converging, -0.5 to -1.4 % at dp = 0.2; -6.2
// to -6.7 % at dp = 0.4 after the walls' soil and the buffers' fixes,
// docs/accuracy.md; 10 % is the largest with a third again for the sections' noise, as for the
// homogeneous dam), the balance closed.
TEST(Embankment, ZonedDamWithCoreAndToeDrain)
{
    const double dp = 0.4, H1 = 4.5;
    CaseRun c("tutorials/seepage/zonedDam", "zonedDam");
    ASSERT_TRUE(runsAt(c, "0.4", "40"));
    const double q = c.steadyValue("discharge");
    expectAllIntoTheDrain(c, "toeDrain");

    const auto e = CaseRun::readTable(c.dir() / "postProcessing/referenceError/0/referenceError.dat");
    EXPECT_LT(CaseRun::mean(e, 1, 10.0, 40.0), 0.5 * dp);
    EXPECT_LT(CaseRun::mean(e, 5, 10.0, 40.0), 0.5 * dp);

    const auto h = CaseRun::readTable(c.dir() / "postProcessing/probes/0/h");
    const Point2 probes[] = {{6, 0.5}, {11, 0.5}, {14.5, 0.3}}; // system/controlDict's
    for (std::size_t k = 0; k < 3; ++k)
    {
        const double ref = referenceHead(c, probes[k]), sph = CaseRun::mean(h, k + 1, 10.0, 40.0);
        EXPECT_LT(ref, H1);
        EXPECT_NEAR(sph, ref, 0.5 * dp) << "probe " << k;
        std::cout << "probe " << k << ": h " << sph << " m (seepPotentialFoam " << ref << ")\n";
    }
    EXPECT_GT(referenceHead(c, probes[0]) - referenceHead(c, probes[2]), 0.5 * H1); // the core holds the head

    const auto s = CaseRun::readTable(c.dir() / "postProcessing/sectionFlow/0/sectionFlow.dat");
    for (std::size_t k = 1; k <= 3; ++k) EXPECT_NEAR(CaseRun::mean(s, k, 10.0, 40.0), q, 0.1 * q) << "section " << k;
    const auto r = CaseRun::readTable(c.dir() / "postProcessing/flowRate/0/flowRate.dat");
    EXPECT_NEAR(CaseRun::mean(r, 3, 10.0, 40.0), q, 0.1 * q); // the toeDrain column
    expectBalanceClosed(c);
}

// tutorials/seepage/damOnFoundation (a dam 4 m high of K = 0.01 m/s on a sand foundation 4 m deep
// of 0.1 m/s, reservoir 3.5 m, tail water 1 m, a cut-off wall 0.8 m thick to 60 % of the
// foundation's depth under the dam's upstream part) at dp = 0.2 m for 6 s from seepPotentialFoam's
// steady state. The reference: water conserved; the sections through the foundation and the dam
// under the crest carry the discharge between them (the discrete flux is continuous only weakly:
// within 0.1 %, as in finiteElementSeepageTests); the wall passes less water and lowers the exit
// gradient beyond the toe (the same case without it, solved here too). The run (measured on
// 2026-12-15, means over 2-6 s; the tutorial's 20 s: docs/accuracy.md): surface within dp/2 RMS
// (measured 0.034 m); the discharge under the crest, foundation and dam together, within 5 % as
// the Darcy dam's (measured +0.2 %; -0.3 % after the walls' soil and the buffers' fixes); up
// through the ground beyond the toe within 10 % (measured +6.3 %, then +4.5 %: the sections
// swing by +-8 % over some 10 s); the pore pressure head within 2 % of the deepest water's depth,
// 7.5 m (issue 15's pressure bias: measured 0.107 m RMS); the exit gradient 1 m beyond the toe
// from the head along a vertical there (the `sets` line), over its top 0.6 m, within a third of
// the reference's same difference (measured 0.094 against 0.083: the SPH heads' bias grows with
// depth); under the wall's foot the discharge is printed, not asserted (2-10 % short: the flow
// under structures, docs/accuracy.md). Nothing enters the walls; the balance closes.
TEST(Embankment, OnAFoundationWithACutOffWall)
{
    const double dp = 0.2, depth = 3.5 + 4.0;
    CaseRun without("tutorials/seepage/damOnFoundation", "damOnFoundationWithoutCutoff");
    without.replace("system/blockParticlesDict",
                    "cutoffFoot      -2.4;           // m, the cut-off wall's foot: 60 % of the foundation's depth\n",
                    "");
    without.replace(
        "system/blockParticlesDict",
        "    cutoff                      // a slurry trench: impervious, from its foot into the dam's base\n"
        "    {\n        type    wall;\n        box     (2 $cutoffFoot) (2.8 0.4);\n    }\n",
        "");
    ASSERT_TRUE(without.runs({"seepPotentialFoam"}));
    CaseRun c("tutorials/seepage/damOnFoundation", "damOnFoundation");
    c.append("system/controlDict", "endTime 6;\nwriteInterval 2;");
    c.replace("system/controlDict", "        writeInterval   5;\n        sets",
              "        writeInterval   2;\n        sets");
    ASSERT_TRUE(c.runs({"seepPotentialFoam", "blockParticles", "seepSphFoam"}));

    const double q = c.steadyValue("discharge");
    EXPECT_NEAR(c.steadyValue("imbalance"), 0.0, 1e-9 * q);
    const double foundation = c.steadyValue("section.foundation"), dam = c.steadyValue("section.dam");
    EXPECT_NEAR(foundation + dam, q, 1e-3 * q);
    EXPECT_GT(foundation, 5 * dam); // the foundation ten times more pervious carries most of it
    EXPECT_LT(q, without.steadyValue("discharge"));
    EXPECT_LT(c.steadyValue("exitGradient.downstreamGround"), without.steadyValue("exitGradient.downstreamGround"));

    const auto e = CaseRun::readTable(c.dir() / "postProcessing/referenceError/0/referenceError.dat");
    EXPECT_LT(CaseRun::mean(e, 1, 2.0, 6.0), 0.5 * dp);
    EXPECT_LT(CaseRun::mean(e, 5, 2.0, 6.0), 0.02 * depth);
    const auto s = CaseRun::readTable(c.dir() / "postProcessing/sectionFlow/0/sectionFlow.dat");
    const double underFoot = CaseRun::mean(s, 1, 2.0, 6.0),
                 crest = CaseRun::mean(s, 2, 2.0, 6.0) + CaseRun::mean(s, 3, 2.0, 6.0),
                 ground = CaseRun::mean(s, 4, 2.0, 6.0);
    EXPECT_NEAR(crest, q, 0.05 * q);
    const double groundRef = c.steadyValue("section.downstreamGround");
    EXPECT_NEAR(ground, groundRef, 0.1 * groundRef);

    // the exit gradient over the top 0.6 m at x = 19 (the `toe` set: y = -0.1, -0.3, ...)
    const MeshSolution fe = readMeshSolutionFile(c.dir() / "postProcessing/seepPotentialFoam/head.vtu");
    const auto feHead = [&](double y) { return y + fe.pressureHeadAt({19.0, y}); };
    const double feExit = (feHead(-0.7) - feHead(-0.1)) / 0.6;
    double sphExit = 0;
    int n = 0;
    for (const char* t : {"2", "4", "6"})
    {
        const auto rows = CaseRun::readTable(c.dir() / "postProcessing/lines" / t / "toe_p_h.xy");
        ASSERT_GE(rows.size(), 4u);
        sphExit += (rows[3][2] - rows[0][2]) / 0.6; // h at 0.6 m below the top point minus h at it
        ++n;
    }
    sphExit /= n;
    EXPECT_NEAR(sphExit, feExit, feExit / 3);
    std::cout << "discharge under the crest " << crest << " m2/s (seepPotentialFoam " << q
              << "), up through the ground " << ground << " (" << groundRef << "), under the wall's foot " << underFoot
              << " (" << c.steadyValue("section.underCutoff") << "); exit gradient at x = 19 over 0.6 m " << sphExit
              << " (" << feExit << "; seepPotentialFoam's at the ground "
              << c.steadyValue("exitGradient.downstreamGround")
              << "); without the wall: " << without.steadyValue("discharge") << " m2/s, exit gradient "
              << without.steadyValue("exitGradient.downstreamGround") << "\n";
    expectBalanceClosed(c);
}

// tutorials/seepage/leveeFlood (a levee 3.5 m high of K = 1 m/s, riverside slope 3:1, landside
// 2:1, a blanket drain 0.5 m thick under the landside part from x = 15.5; the river rises from
// 1 m to the flood level, 3 m, over 10 s) at dp = 0.4 m for 80 s from the dry levee.
// The reference at the flood (seepPotentialDict `levelsAt 10`): the same problem as the river held
// at 3 m (its discharge to rounding), and at levelsAt 0 the river's first level's; all of it into
// the drain, none out of the landside slope; below the bound Charny's identity gives between the
// column where the flood meets the slope (x = 9) and the drain's edge, H^2 / (2 (15.5 - 9)), and,
// as the engineer's check, above Casagrande's basic parabola K (sqrt(d^2 + H^2) - d) from the
// point 0.3 of the wetted slope in from the waterline (d = 9.2 m: 0.477 m2/s; measured 21 % above
// it on this flat 3:1 slope). The run: the flood fills the levee before the drain runs (the drain
// dry at 10 s, the water in the domain growing), then steady: surface and pore pressure head
// within dp/2 RMS (measured 0.135 and 0.103 m over 40-60 s), the inflow and the drain's discharge
// within 15 % of the reference over 40-80 s: measured over 40-60 s -10.4 % (-11.8 % after the
// walls' soil and the buffers' fixes; -10 % at dp = 0.2, +3.5 %
// and still rising at 50 s at dp = 0.1, the river standing 0.15 m high over the slope: an SPH
// defect of flow entering soil through a submerged slope, not explained yet, docs/accuracy.md),
// 15 % that deficit with half again for its spread. The window was 40-60 s until 2026-12-24: the
// river's volume in the domain swings by up to 1.6 m2 within 5 s (water surging back into the
// inlet's buffer and out again), and a 20 s mean of the inflow read 0.43 m2/s over 40-60 s and
// 0.58 over 60-80 s in one run (the kernel gradient over its lattice moment) whose drain and
// sections held 0.50 throughout; over 40-80 s that run's inflow read 0.508 (-12.2 %), the build
// before it's 0.508 as well, into the drain 0.504 and 0.500. The balance closed.
TEST(Embankment, LeveeUnderAFloodWithALandsideDrain)
{
    const double dp = 0.4, H = 3.0;
    CaseRun c("tutorials/seepage/leveeFlood", "leveeFlood");
    ASSERT_TRUE(runsAt(c, "0.4", "80"));
    const double q = c.steadyValue("discharge");
    expectAllIntoTheDrain(c, "drain");
    // the river held at its first level (1 m) and at the flood's (3 m), against the table read at 0 and 10 s
    for (const auto& [levelsAt, level] : {std::pair{"", "1"}, std::pair{"levelsAt 10;", "3"}})
    {
        CaseRun held("tutorials/seepage/leveeFlood", std::string("leveeHeld") + level);
        held.replace("system/blockParticlesDict", "levelTable ((0 $river) (10 $flood));",
                     std::string("level ") + level + ";");
        held.replace("system/blockParticlesDict", "flood           3;              // m, the flood level\n", "");
        held.replace("system/seepPotentialDict", "levelsAt        10;", "");
        ASSERT_TRUE(held.runs({"seepPotentialFoam"}));
        CaseRun table("tutorials/seepage/leveeFlood", std::string("leveeTable") + level);
        table.replace("system/seepPotentialDict", "levelsAt        10;", levelsAt);
        ASSERT_TRUE(table.runs({"seepPotentialFoam"}));
        EXPECT_NEAR(table.steadyValue("discharge"), held.steadyValue("discharge"), 1e-12) << "level " << level;
    }
    const double d = 15.5 - (9.0 - 0.3 * 9.0), casagrande = std::sqrt(d * d + H * H) - d;
    EXPECT_LT(q, H * H / (2.0 * (15.5 - 9.0)));
    EXPECT_GT(q, casagrande);

    const auto rates = CaseRun::readTable(c.dir() / "postProcessing/flowRate/0/flowRate.dat");
    EXPECT_EQ(CaseRun::mean(rates, 3, 9.0, 10.0), 0.0); // the drain, before the water reaches it
    const auto e = CaseRun::readTable(c.dir() / "postProcessing/referenceError/0/referenceError.dat");
    EXPECT_LT(CaseRun::mean(e, 1, 40.0, 60.0), 0.5 * dp);
    EXPECT_LT(CaseRun::mean(e, 5, 40.0, 60.0), 0.5 * dp);
    const double inflow = CaseRun::mean(rates, 1, 40.0, 80.0), drained = CaseRun::mean(rates, 3, 40.0, 80.0);
    EXPECT_NEAR(inflow, q, 0.15 * q);
    EXPECT_NEAR(drained, q, 0.15 * q);
    const auto s = CaseRun::readTable(c.dir() / "postProcessing/sectionFlow/0/sectionFlow.dat");
    std::cout << "seepPotentialFoam " << q << " m2/s (Casagrande's parabola " << casagrande << "); SPH inflow "
              << inflow << ", into the drain " << drained << ", under the crest " << CaseRun::mean(s, 1, 40.0, 80.0)
              << ", before the drain " << CaseRun::mean(s, 2, 40.0, 80.0) << "\n";
    const auto b = CaseRun::readTable(c.dir() / "postProcessing/waterBalance/0/waterBalance.dat");
    EXPECT_GT(b[2][1], b[0][1] + 5.0); // at 10 s: the flood has filled the levee's riverside part
    expectBalanceClosed(c);
}
