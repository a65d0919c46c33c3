// Sheet piles (blocks/SheetPileBlock.C, walls/ThinWalls.H): a wall down to a line keeps the water
// of its two sides apart, and each side's water feels it as it feels an ordinary wall.
#include "CaseRun.H"
#include "MeshSolutionFile.H"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>

using namespace seep;
using namespace seep::test;

namespace {

// Water particles with x below and above `x` in time directory `time`.
std::pair<long, long> sides(const CaseRun& c, const std::string& time, double x)
{
    const auto type = readLabelField(c.dir() / time / "type");
    const auto positions = readVectorField(c.dir() / time / "positions");
    long left = 0, right = 0;
    for (std::size_t i = 0; i < type.size(); ++i)
        if (type[i] == 0) (positions[i][0] < x ? left : right) += 1;
    return {left, right};
}

const std::string probes = "(1 0.05 0)\n            (1 0.5 0)\n            (1 0.9 0)";

// The fall in head across a pile at height y, between points dx either side of it: the SPH run's
// (the first two probes stand there, h means over t0 .. t1) and seepPotentialFoam's (head.vtu).
struct HeadFall
{
    double sph, reference;
};
HeadFall headFallAcross(const CaseRun& c, double dx, double y, double t0, double t1)
{
    const MeshSolution fe = readMeshSolutionFile(c.dir() / "postProcessing/seepPotentialFoam/head.vtu");
    const auto h = CaseRun::readTable(c.dir() / "postProcessing/probes/0/h");
    return {CaseRun::mean(h, 1, t0, t1) - CaseRun::mean(h, 2, t0, t1),
            fe.pressureHeadAt({-dx, y}) - fe.pressureHeadAt({dx, y})}; // h = y + pressure head, same y
}

// Of the water particles of time directory `time` that were in the start's (time 0) above
// `above`: how many there are still, and how many are on the other side of x = 0 now.
std::pair<long, long> followedAndCrossed(const CaseRun& c, const std::string& time, double above)
{
    const auto id0 = readLabelField(c.dir() / "0/id"), id = readLabelField(c.dir() / time / "id");
    const auto x0 = readVectorField(c.dir() / "0/positions"), x = readVectorField(c.dir() / time / "positions");
    const auto type = readLabelField(c.dir() / time / "type");
    std::map<long, Vector3> start;
    for (std::size_t i = 0; i < id0.size(); ++i) start[id0[i]] = x0[i];
    long crossed = 0, followed = 0;
    for (std::size_t i = 0; i < id.size(); ++i)
    {
        const auto s = start.find(id[i]);
        if (type[i] != 0 || s == start.end() || s->second[1] < above) continue;
        ++followed;
        crossed += (s->second[0] < 0) != (x[i][0] < 0);
    }
    return {followed, crossed};
}

} // namespace

// The tank 2 m wide split at x = 1 by a pile from the base to above the water, 1 m of water on its
// left, 0.5 m on its right, held 5 s; against the two halves as tanks of their own, each with an
// ordinary wall where the pile stands. No particle may cross (none changes side at any written
// time). The pressures beside the pile (dp/2 from it, at its foot and up it) and away from it
// must be those of the walled half at the same point: a leak of a tenth of the 4.9 kPa across
// the pile would show 490 Pa on either side. Tolerance rho0 g dp/4 = 123 Pa, half the tank test's
// (tankTest.C), as the two runs differ in no geometry, only in how the pile's dummies are seen
// (in the first state, thinWallTests.C: the same rates to rounding); the rest is the acoustic
// noise left in a 2 s mean. Measured on 2026-12-15: within 1 to 83 Pa at the six probes (the left
// foot 9766 Pa against 9849 beside a wall; hydrostatic there 9565).
TEST(SheetPile, HoldsTwoLevelsApartAsWallsDo)
{
    const double dp = 0.05, rho0 = 1000.0, g = 9.81;
    const std::string leftAt = "(0.5 0.05 0)\n            (0.975 0.025 0)\n            (0.975 0.5 0)",
                      rightAt = "(1.025 0.025 0)\n            (1.025 0.25 0)\n            (1.5 0.25 0)";
    const auto tank = [&](const std::string& name, const std::string& blocks, const std::string& at) {
        auto c = std::make_unique<CaseRun>("tutorials/hydrostatic/tank", name);
        c->append("system/blockParticlesDict", "dp 0.05;\nblocks\n(\n" + blocks + ");\n");
        c->replace("system/controlDict", probes, at);
        c->append("system/controlDict", "endTime 5;\nwriteInterval 1;");
        return c;
    };
    const auto split = tank("pileTank",
                            "    left  { type fluid; box (0 0) (1 1); }\n"
                            "    right { type fluid; box (1 0) (2 0.5); }\n"
                            "    pile  { type sheetPile; line ((1 0) (1 1.3)); }\n"
                            "    tank  { type wall; box (0 0) (2 1.4); sides (bottom left right); }\n",
                            leftAt + "\n            " + rightAt);
    const auto left = tank("leftHalf",
                           "    water { type fluid; box (0 0) (1 1); }\n"
                           "    tank  { type wall; box (0 0) (1 1.4); sides (bottom left right); }\n",
                           leftAt);
    const auto right = tank("rightHalf",
                            "    water { type fluid; box (1 0) (2 0.5); }\n"
                            "    tank  { type wall; box (1 0) (2 1.4); sides (bottom left right); }\n",
                            rightAt);
    for (const auto* c : {split.get(), left.get(), right.get()})
        ASSERT_TRUE(c->runs({"blockParticles", "seepSphFoam"}));

    const auto start = sides(*split, "0", 1.0);
    EXPECT_EQ(start, std::make_pair(400L, 200L));
    for (const char* t : {"1", "2", "3", "4", "5"}) EXPECT_EQ(sides(*split, t, 1.0), start) << "t = " << t;

    const auto p = CaseRun::readTable(split->dir() / "postProcessing/probes/0/p");
    const auto pl = CaseRun::readTable(left->dir() / "postProcessing/probes/0/p");
    const auto pr = CaseRun::readTable(right->dir() / "postProcessing/probes/0/p");
    const double tolerance = 0.25 * rho0 * g * dp;
    const char* where[] = {"left, centre, y = 0.05",    "left, at the pile's foot", "left, beside the pile",
                           "right, at the pile's foot", "right, beside the pile",   "right, centre"};
    for (std::size_t k = 1; k <= 6; ++k)
    {
        const auto& half = k <= 3 ? pl : pr;
        const double here = CaseRun::mean(p, k, 3.0, 5.0), walled = CaseRun::mean(half, k <= 3 ? k : k - 3, 3.0, 5.0);
        EXPECT_NEAR(here, walled, tolerance) << where[k - 1];
        std::cout << where[k - 1] << ": " << here << " Pa beside the pile, " << walled << " beside a wall\n";
    }
    // and the two sides' pressures are their own depths' (far apart: no mixing of the two)
    EXPECT_NEAR(CaseRun::mean(p, 4, 3.0, 5.0), rho0 * g * (0.5 - 0.025), 0.05 * rho0 * g * 0.5);
    EXPECT_NEAR(CaseRun::mean(p, 2, 3.0, 5.0), rho0 * g * (1.0 - 0.025), 0.05 * rho0 * g * 1.0);
    EXPECT_TRUE(split->nothingLost());
}

// A sheet pile driven to half the depth of a soil layer T = 2 m thick, 2 T long either side,
// between reservoirs 1 m and 0.5 m over the ground (tests/integration/cases/sheetPileLayer).
// seepPotentialFoam from the case's blocks (and its exit gradient, below): Harr's discharge for a
// pile to half the depth of an endless layer, Q = K dH K(lambda')/(2 K(lambda)) = K dH / 2 (lambda = sin(pi d/(2 T))),
// within 1 %: the layer's closed ends change it by about exp(-pi L/T) = exp(-2 pi) = 0.2 %, the mesh by 0.2 %
// (finiteElementSeepageTests.C, SheetPile). The SPH run at dp = 0.1 m, 3 s (steady from 0.5 s): no particle crosses the
// pile (none that started above y = -0.5 is on the other side now: going round the tip takes it over 1 m at under 0.1
// m/s), and the head falls across the pile half way down it by at least 90 % of the reference's fall there (a leak
// through the pile would lessen it). The SPH discharge is 8 to 21 % below the reference (measured on 2026-12-15 through
// the upstream ground, under the tip and through the downstream ground), printed here, not asserted: the same SPH falls
// 6 to 12 % short under a weir on the same layer and 4 % under a 0.4 m cut-off wall, an SPH error of confined flow
// entering through the ground, open (docs/accuracy.md, "Sheet pile in a layer").
TEST(SheetPile, FlowUnderItsTipInALayer)
{
    const double K = 0.1, dH = 0.5;
    CaseRun c("tests/integration/cases/sheetPileLayer", "sheetPileLayer");
    ASSERT_TRUE(c.runs({"seepPotentialFoam", "blockParticles", "seepSphFoam"}));
    const double q = c.steadyValue("discharge");
    EXPECT_NEAR(q, K * dH / 2, 0.01 * K * dH / 2);
    EXPECT_NEAR(c.steadyValue("inflow.tail"), -q, 1e-9 * q);
    // the exit gradient along the downstream ground (system/seepPotentialDict): largest at the
    // pile, Harr's i(0) = pi dH / (4 T lambda K(lambda)) = 0.14977, within 2 % (the first edge's
    // linear gradient, asserted to 2e-2 on the graded meshes of finiteElementSeepageTests.C, and
    // the closed ends' 0.3 %; measured +1.3 %); the critical gradient of the layer's soil
    // (porosity 0.3, grains 2650 kg/m3) (2.65 - 1)(1 - 0.3) = 1.155 and the safety against heave
    // their ratio
    const double lambda = std::sin(M_PI / 4), ellipticK = 1.8540746773013719; // K(sin 45 deg)
    const double exitExact = M_PI * dH / (4 * 2.0 * lambda * ellipticK);
    EXPECT_NEAR(c.steadyValue("exitGradient.downstream"), exitExact, 0.02 * exitExact);
    EXPECT_NEAR(c.steadyValue("criticalGradient.downstream"), 1.155, 1e-12);
    EXPECT_NEAR(c.steadyValue("heaveSafety.downstream"), 1.155 / c.steadyValue("exitGradient.downstream"), 1e-8);

    const auto [followed, crossed] = followedAndCrossed(c, "3", -0.5);
    EXPECT_GT(followed, 900);
    EXPECT_EQ(crossed, 0);

    const auto [fall, feFall] = headFallAcross(c, 0.05, -0.5, 0.5, 3.0);
    EXPECT_GT(fall, 0.9 * feFall);
    const auto sections = CaseRun::readTable(c.dir() / "postProcessing/sections/0/sectionFlow.dat");
    std::cout << "discharge under the tip " << CaseRun::mean(sections, 1, 0.5, 3.0) << " m2/s, through the ground "
              << CaseRun::mean(sections, 2, 0.5, 3.0) << " and " << -CaseRun::mean(sections, 3, 0.5, 3.0)
              << "; seepPotentialFoam " << q << "; head fall across the pile " << fall << " m (" << feFall << ")\n";
    EXPECT_TRUE(c.nothingLost());
}

// tutorials/seepage/sheetPileCofferdam, 8 s of it (steady after about 5 s): one side of a
// cofferdam, the river 1 m over the ground outside, the excavation inside dug 2 m and pumped dry
// from its floor (a drain). seepPotentialFoam: what enters from the river is pumped from the floor
// (imbalance to the solver's tolerance), the exit gradient on the floor beside the pile and the
// safety against heave, the layer's critical gradient 1.155 over it. SPH: no particle crosses the
// pile, water is pumped, the water balance is closed, the head falls across the pile by at
// least 90 % of the reference's fall there (measured 110 %), and the exit gradient beside the
// pile, from the head along its face, is the reference's within a third (below). The pumping
// rate is printed beside the reference's, not asserted (10-21 % short, docs/accuracy.md, as for
// the pile in a layer).
TEST(SheetPile, CofferdamTutorial)
{
    CaseRun c("tutorials/seepage/sheetPileCofferdam", "sheetPileCofferdam");
    c.append("system/controlDict", "endTime 8;\nwriteInterval 8;");
    c.replace("system/controlDict", "        writeInterval   5;\n        sets",
              "        writeInterval   0.5;\n        sets");
    ASSERT_TRUE(c.runs({"seepPotentialFoam", "blockParticles", "seepSphFoam"}));
    const double q = c.steadyValue("discharge");
    EXPECT_GT(q, 0.0);
    EXPECT_NEAR(c.steadyValue("outflow.pumpedFloor"), q, 1e-6 * q);
    const double exit = c.steadyValue("exitGradient.floor");
    EXPECT_GT(exit, 0.0);
    EXPECT_NEAR(c.steadyValue("criticalGradient.floor"), 1.855 - 0.7, 1e-12); // 1855/1000 - (1 - 0.3)
    EXPECT_NEAR(c.steadyValue("heaveSafety.floor"), 1.155 / exit, 1e-8);

    const auto [followed, crossed] = followedAndCrossed(c, "8", -3.5); // round the tip: over 2 m
    EXPECT_GT(followed, 1000);
    EXPECT_EQ(crossed, 0);

    const auto rates = CaseRun::readTable(c.dir() / "postProcessing/flowRate/0/flowRate.dat");
    const double pumped = CaseRun::mean(rates, 4, 4.0, 8.0); // the pumpedFloor column
    EXPECT_GT(pumped, 0.0);
    const auto balance = CaseRun::readTable(c.dir() / "postProcessing/waterBalance/0/waterBalance.dat");
    EXPECT_LT(std::abs(balance.back()[4]), 1e-9);

    const auto [fall, feFall] = headFallAcross(c, 0.1, -3.0, 4.0, 8.0);
    EXPECT_GT(fall, 0.9 * feFall);
    // the exit gradient beside the pile as the particles resolve it: the head along the pile's
    // face (the `pileFace` set at y = -2.1, -2.3, ...) from 0.3 to 0.9 m below the floor, its
    // mean over the sets written at 4-8 s, against the reference's same difference, within a
    // third (measured -20 %). One instant is not a measurement: over the 17 writes of 4-8 s
    // every 0.25 s it scatters by 14 % (standard deviation 0.037-0.039 against a mean of 0.265,
    // 2026-12-24), and the instant at 8 s alone read -16 % at delta 0.05 and -26 % at 0.1
    // where the means were 0.2648 and 0.2681. Nearer the floor the SPH pressure does not fall to
    // the drain's zero: 0.1 m below it the pressure head reads 0.17 m against 0.13 m, a boundary
    // layer of the free-draining boundary a kernel deep (printed, at 8 s).
    const MeshSolution fe = readMeshSolutionFile(c.dir() / "postProcessing/seepPotentialFoam/head.vtu");
    const auto feHead = [&](double y) { return y + fe.pressureHeadAt({0.1, y}); };
    double sphExit = 0.0;
    int writes = 0;
    for (const auto& [t, dir] : CaseRun::writtenTimes(c.dir() / "postProcessing/lines"))
    {
        if (t < 4.0 - 1e-6) continue;
        const auto at = CaseRun::readTable(dir / "pileFace_p_h.xy");
        ASSERT_GE(at.size(), 5u) << "the pileFace set at " << t << " s";
        sphExit += (at[4][2] - at[1][2]) / 0.6;
        ++writes;
    }
    ASSERT_GE(writes, 8); // every 0.5 s from 4 to 8 s
    sphExit /= writes;
    const auto face = CaseRun::readTable(c.dir() / "postProcessing/lines/8/pileFace_p_h.xy");
    ASSERT_FALSE(face.empty());
    const double feExit = (feHead(-2.9) - feHead(-2.3)) / 0.6;
    EXPECT_NEAR(sphExit, feExit, feExit / 3);
    std::cout << "pumping rate " << pumped << " m2/s (seepPotentialFoam " << q << "), head fall across the pile "
              << fall << " m (" << feFall << "), exit gradient " << exit << ", safety against heave "
              << c.steadyValue("heaveSafety.floor")
              << "; exit gradient 0.3-0.9 m below the floor beside the pile (mean of 4-8 s): SPH " << sphExit
              << ", seepPotentialFoam " << feExit << "; pressure head 0.1 m below the floor: SPH " << face[0][2] + 2.1
              << " m, seepPotentialFoam " << feHead(-2.1) + 2.1 << " m\n";
}
