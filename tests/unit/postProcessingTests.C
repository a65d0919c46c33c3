// Function objects measured on particle sets whose answer is known exactly.
#include "FreeSurface.H"
#include "FunctionObject.H"
#include "InputErrorText.H"
#include "Interpolation.H"
#include "SectionFlow.H"
#include "SteadyApproach.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <vector>

using namespace seep;

namespace {

// Water on the lattice of [0, 4] x [0, depth] at spacing dp, velocity u(y) along x, over a base of
// dummy wall particles at rest (which must not count).
template<class Profile>
System<2> channel(double dp, double depth, Profile u)
{
    System<2> sys;
    sys.dp = dp;
    sys.h = 1.5 * dp;
    const double rho0 = 1000.0;
    for (double y = 0.5 * dp; y < depth; y += dp)
        for (double x = 0.5 * dp; x < 4.0; x += dp)
            sys.fluid.add(Vec<2>(x, y), Vec<2>(u(y), 0.0), rho0, 0.0, rho0 * dp * dp, Kind::fluid, 0);
    for (double y = -0.5 * dp; y > -4 * dp; y -= dp)
        for (double x = 0.5 * dp; x < 4.0; x += dp)
        {
            sys.wall.x.push_back(Vec<2>(x, y));
            sys.wall.v.push_back(Vec<2>::Zero());
        }
    return sys;
}

} // namespace

// A uniform stream of depth 2 m at 0.3 m/s carries 0.6 m2/s through every line, whatever its
// position relative to the lattice. Tolerance 1e-3 relative: the lattice sum of the 1-D weight
// (spacing h/1.5) reproduces its integral to 0.09 % at worst (computed: +0.07 % on a lattice
// node, -0.07 % halfway between two); the depth is exact.
TEST(SectionFlow, UniformStreamOverAWall)
{
    const System<2> sys = channel(0.1, 2.0, [](double) { return 0.3; });
    for (double x : {1.0, 1.53, 2.0, 2.97})
        EXPECT_NEAR(SectionFlow<2>::discharge(sys, x), 0.6, 0.6e-3) << "at x = " << x;
}

// A sheared stream u = y (m/s) of depth 2 m: q = 2 m2/s. The lattice's midpoint rule in y is
// exact for a linear profile, so the tolerance is that of the weights in x (0.1 %).
TEST(SectionFlow, LinearProfileIntegratesExactly)
{
    const System<2> sys = channel(0.05, 2.0, [](double y) { return y; });
    EXPECT_NEAR(SectionFlow<2>::discharge(sys, 2.0), 2.0, 2.0e-3);
}

// Segments: through any line from the base to above the surface of the uniform stream, 0.3 m/s
// over 2 m, the discharge is 0.6 m2/s whatever its slope; drawn downwards it counts -0.6; one
// rising 0.1 m over 2 m inside the stream carries 0.3 x 0.1 = 0.03 m2/s of it, and 0.5 m2/s of a
// uniform upward 0.25 m/s over its 2 m. Tolerance as for the vertical lines (0.1 %): the weight is the same,
// across the lattice's columns or rows.
TEST(SectionFlow, SlopedSegments)
{
    using Line = SectionFlow<2>::Line;
    const System<2> sys = channel(0.1, 2.0, [](double) { return 0.3; });
    for (const Line& l : {Line{{1.0, 0.0}, {2.0, 2.5}}, Line{{2.9, 0.0}, {1.3, 2.4}}, Line{{2.0, 0.0}, {2.0, 3.0}}})
        EXPECT_NEAR(SectionFlow<2>::discharge(sys, l), 0.6, 0.6e-3) << l.a[0] << ' ' << l.b[0];
    EXPECT_NEAR(SectionFlow<2>::discharge(sys, Line{{2.0, 2.5}, {1.0, 0.0}}), -0.6, 0.6e-3);
    EXPECT_NEAR(SectionFlow<2>::discharge(sys, Line{{1.0, 1.0}, {3.0, 1.1}}), 0.03, 0.03e-3);
    System<2> up = channel(0.1, 2.0, [](double) { return 0.0; });
    for (auto& v : up.fluid.v) v = Vec<2>(0.0, 0.25);
    // drawn leftwards the right-hand normal points up
    EXPECT_NEAR(SectionFlow<2>::discharge(up, Line{{3.0, 1.0}, {1.0, 1.05}}), 0.5, 0.5e-3);
}

// Buffer particles are the reservoir's, not the domain's water: they are left out.
TEST(SectionFlow, CountsWaterOnly)
{
    System<2> sys = channel(0.1, 1.0, [](double) { return 1.0; });
    for (auto& k : sys.fluid.kind) k = Kind::inlet;
    EXPECT_EQ(SectionFlow<2>::discharge(sys, 2.0), 0.0);
}

// Sample points are checked against the particles before the run: beside or below all of them an
// error (it would never see water), above all of them a warning (water may rise there).
TEST(FunctionObjects, SamplesOutsideTheCaseAreRefused)
{
    // particles at x 0.05 .. 3.95, y -0.35 .. 0.95; a sample sees them within 2h = 0.3
    const System<2> sys = channel(0.1, 1.0, [](double) { return 0.0; });
    const auto make = [&](const std::string& text) {
        return makeFunctionObjects(Dictionary::parse(text, "system/controlDict"), "/nonexistent", 0.0, 1.0, 6, sys);
    };
    const auto errorOf = [&](const std::string& text) { return test::inputErrorOf([&] { make(text); }); };
    EXPECT_EQ(errorOf("probes { type probes; fields (p); probeLocations ((1 0.5 0)\n (5 0.5 0)); }"),
              "system/controlDict:1: keyword 'probeLocations': probe 1 at (5 0.5 0) lies outside the case's particles "
              "(x from -0.25 to 4.25, y from -0.65 to 1.25): it would never sample water");
    // on the edge of the water's box, within the support: accepted
    EXPECT_EQ(make("probes { type probes; fields (p); probeLocations ((4.1 0.5 0)); }").size(), 1u);
    EXPECT_NE(errorOf("probes { type probes; fields (p); probeLocations ((1 -2 0)); }")
                  .find("probe 0 at (1 -2 0) lies "
                        "outside"),
              std::string::npos);
    EXPECT_NE(errorOf("q { type sectionFlow; sections (1 -3); }").find("section x = -3 lies outside"),
              std::string::npos);
    EXPECT_NE(errorOf("s { type freeSurface; xRange (5 6); }").find("keyword 'xRange': xRange (5"), std::string::npos);

    testing::internal::CaptureStderr();
    EXPECT_EQ(make("probes { type probes; fields (p); probeLocations ((1 0.5 0) (1 3 0)); }").size(), 1u);
    const std::string warnings = testing::internal::GetCapturedStderr();
    EXPECT_NE(warnings.find("Warning: system/controlDict:1: keyword 'probeLocations': probe 1 at (1 3 0) lies above "
                            "every particle of the case"),
              std::string::npos)
        << warnings;
}

// sets (Sets.H): entries a set cannot be are refused with their line and keyword; both of
// OpenFOAM's forms of the list of sets are read.
TEST(FunctionObjects, SetsRefuseWhatIsNotALine)
{
    const System<2> sys = channel(0.1, 1.0, [](double) { return 0.0; });
    const auto make = [&](const std::string& text) {
        return makeFunctionObjects(Dictionary::parse(text, "system/controlDict"), "/nonexistent", 0.0, 1.0, 6, sys);
    };
    const auto errorOf = [&](const std::string& text) { return test::inputErrorOf([&] { make(text); }); };
    const std::string line = "{ type uniform; start (0 0 0); end (3 0 0); nPoints 11; }";
    EXPECT_EQ(make("l { type sets; fields (p h U); sets { base " + line + " } }").size(), 1u);
    EXPECT_EQ(make("l { type sets; fields (p); sets ( base " + line + " ); }").size(), 1u);
    EXPECT_EQ(errorOf("l { type sets; fields (p q); sets { base " + line + " } }"),
              "system/controlDict:1: keyword 'fields': sets can sample p, U and h, not 'q'");
    EXPECT_EQ(errorOf("l { type sets; fields (p);\n sets { base { type cloud; start (0 0 0); end (3 0 0); nPoints 11; "
                      "} } }"),
              "system/controlDict:2: keyword 'type': a set is `type uniform;` (or lineUniform): nPoints evenly from "
              "start to end, not 'cloud'");
    EXPECT_EQ(errorOf("l { type sets; fields (p); sets { base { type uniform; start (0 0 0); end (0 0 0); nPoints 11; "
                      "} } }"),
              "system/controlDict:1: keyword 'end': the set's end is its start: it has no length");
    EXPECT_EQ(errorOf("l { type sets; fields (p); sets { base { type uniform; start (0 0 0); end (3 0 0); nPoints 1; "
                      "} } }"),
              "system/controlDict:1: keyword 'nPoints': a set needs nPoints >= 2");
    EXPECT_NE(errorOf("l { type sets; fields (p); sets { base { type uniform; start (0 0 0); end (9 0 0); nPoints 5; "
                      "} } }")
                  .find("keyword 'end': set base's end (9 0 0) lies outside the case's particles"),
              std::string::npos);
    EXPECT_NE(errorOf("l { type sets; fields (p); axis z; sets { base " + line + " } }").find("keyword 'axis'"),
              std::string::npos);
    EXPECT_EQ(errorOf("l { type sets; fields (p); sets { } }"),
              "system/controlDict:1: keyword 'sets': give at least one set: sets { base { type uniform; start (..); "
              "end (..); nPoints N; } }");
}

// A function object is one type and its registration line, here in this file: controlDict
// selects it by its name, its constructor checks its own entries, and an unknown type's error
// lists every registered one.
namespace {

class WaterCount final : public FunctionObject<2>
{
public:
    explicit WaterCount(const FunctionObjectArgs<2>& a) : FunctionObject<2>(a)
    {
        a.dict.checkKeywords({"type", "writeInterval", "writeControl"});
        counted = long(a.sys.fluid.size());
    }
    void write(double, const System<2>&, const RateEvaluator<2>&) override {}
    long counted = 0;
};

} // namespace

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(FunctionObjectTable, testWaterCount, makeFunctionObject<WaterCount>)

TEST(FunctionObjects, ANewTypeIsOneClassAndOneRegistration)
{
    const System<2> sys = channel(0.1, 1.0, [](double) { return 0.0; });
    const auto make = [&](const std::string& text) {
        return makeFunctionObjects(Dictionary::parse(text, "system/controlDict"), "/nonexistent", 0.0, 1.0, 6, sys);
    };
    const auto objects = make("n { type testWaterCount; writeInterval 0.5; }");
    ASSERT_EQ(objects.size(), 1u);
    const auto* count = dynamic_cast<const WaterCount*>(objects[0].get());
    ASSERT_NE(count, nullptr);
    EXPECT_EQ(count->counted, long(sys.fluid.size()));
    EXPECT_EQ(count->name(), "n");
    EXPECT_EQ(test::inputErrorOf([&] { make("n { type testWaterCount; bogus 1; }"); }),
              "system/controlDict:1: unknown keyword 'bogus'; valid keywords: type, writeControl, writeInterval");
    EXPECT_EQ(
        test::inputErrorOf([&] { make("n { type testWaterCont; }"); }),
        "system/controlDict:1: keyword 'type': unknown value 'testWaterCont'; did you mean 'testWaterCount'? "
        "(valid: flowRate, freeSurface, probes, referenceError, sectionFlow, sets, testWaterCount, waterBalance)");
}

// waterBalance: the domain's water against what crossed the planes. A particle that goes out
// through an outlet (its kind changes, the counter takes its volume) leaves the balance closed;
// one removed without a count (lost) shows as the imbalance, its volume m/rho0 exactly.
TEST(FunctionObjects, WaterBalanceClosesUnlessWaterIsLost)
{
    System<2> sys = channel(0.1, 1.0, [](double) { return 0.0; });
    const auto dir = std::filesystem::temp_directory_path() / "seepSphWaterBalanceTest";
    std::filesystem::remove_all(dir);
    auto objects =
        makeFunctionObjects(Dictionary::parse("b { type waterBalance; }", "system/controlDict"), dir, 0.0, 1.0, 6, sys);
    ASSERT_EQ(objects.size(), 1u);
    const double rho0 = sys.constants.eos.rho0;
    std::size_t a = 0, b = 0; // two water particles
    while (sys.fluid.kind[a] != Kind::fluid) ++a;
    for (b = a + 1; sys.fluid.kind[b] != Kind::fluid; ++b)
    {}
    const double va = sys.fluid.mass[a] / rho0, vb = sys.fluid.mass[b] / rho0;
    const auto rates = makeRateEvaluator(SchemeSettings{}, sys);
    objects[0]->write(0.0, sys, *rates);
    sys.fluid.kind[a] = Kind::outlet; // out through the outlet, counted
    sys.counters.volumeOut += va;
    objects[0]->write(1.0, sys, *rates);
    sys.fluid.removeIf([&](std::size_t i) { return i == b; }); // lost, not counted
    objects[0]->write(2.0, sys, *rates);
    std::vector<std::vector<double>> rows;
    std::ifstream in(dir / "postProcessing/b/0/waterBalance.dat");
    for (std::string line; std::getline(in, line);)
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream values(line);
        rows.emplace_back(std::istream_iterator<double>(values), std::istream_iterator<double>());
    }
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0][4], 0.0);
    EXPECT_NEAR(rows[1][1], rows[0][1] - va, 1e-12);
    EXPECT_NEAR(rows[1][3], va, 1e-15);
    EXPECT_NEAR(rows[1][4], 0.0, 1e-12);
    EXPECT_NEAR(rows[2][4], -vb, 1e-12);
    std::filesystem::remove_all(dir);
}

// stopAt steadyState's estimate of the distance a settling surface still has to go
// (SteadyApproach.H) on surfaces of 40 columns, s_k = mode * A r^k (+ noise), checks one step of k apart.
namespace {

struct SurfaceChange
{
    double moved = 0.0, mean = 0.0;
};

SurfaceChange changeBetween(const std::vector<double>& now, const std::vector<double>& before)
{
    SurfaceChange c;
    for (std::size_t i = 0; i < now.size(); ++i)
    {
        c.moved += (now[i] - before[i]) * (now[i] - before[i]);
        c.mean += now[i] - before[i];
    }
    c.moved = std::sqrt(c.moved / double(now.size()));
    c.mean /= double(now.size());
    return c;
}

// The surface at check k: a rising mode (a dam filling), its amplitude r^k, plus noise of sigma.
std::vector<double> settling(int k, double r, double sigma, std::mt19937& random)
{
    std::normal_distribution<double> noise(0.0, sigma);
    std::vector<double> s(40);
    for (std::size_t i = 0; i < s.size(); ++i)
        s[i] = 5.0 - (1.0 + 0.5 * std::sin(0.1 * double(i))) * std::pow(r, k) + (sigma > 0 ? noise(random) : 0.0);
    return s;
}

double rms(const std::vector<double>& a, const std::vector<double>& b) { return changeBetween(a, b).moved; }

// The estimate after the changes between the surfaces s[0..k] (one check each).
double remainingAfter(const std::vector<std::vector<double>>& s, std::size_t k)
{
    SteadyApproach a;
    for (std::size_t j = 1; j <= k; ++j)
    {
        const SurfaceChange c = changeBetween(s[j], s[j - 1]);
        a.add(c.moved, c.mean, long(s[j].size()));
    }
    return a.remaining();
}

} // namespace

// Without noise the estimate is the geometric tail exactly, the RMS distance from the steady
// surface (the mode's amplitude left), at any ratio, from the second change on; the change alone
// is (1 - r) / r of it.
TEST(SteadyApproach, GeometricTailOfASettlingSurface)
{
    std::mt19937 random(1);
    for (double r : {0.3, 0.5, 0.8, 0.95})
    {
        std::vector<std::vector<double>> s;
        for (int k = 0; k < 9; ++k) s.push_back(settling(k, r, 0, random));
        const auto steady = settling(1000, r, 0, random);
        EXPECT_TRUE(std::isinf(remainingAfter(s, 1))) << "one change: no ratio yet";
        for (std::size_t k = 2; k < s.size(); ++k)
            EXPECT_NEAR(remainingAfter(s, k), rms(s[k], steady), 1e-12 * rms(s[k], steady) + 1e-15)
                << "r = " << r << ", check " << k;
    }
}

// With the particles' jitter of the surface (sigma 0.007 m a column, about what the Darcy dam's
// surface shows at dp 0.25 m), the estimate stays within a third of the distance while the mode's
// mean change stands ten times out of the noise of a mean change (sigma sqrt(2 / 40)), and is
// larger than the change itself there. At rest, where the surface only jitters, the estimate is
// the jitter itself at most checks: two checks in a row pass a tolerance of twice the jitter
// within the first few.
TEST(SteadyApproach, NoisyApproachAndJitterAtRest)
{
    std::mt19937 random(7);
    const double r = 0.7, sigma = 0.007, meanNoise = sigma * std::sqrt(2.0 / 40.0);
    const auto steady = settling(1000, r, 0, random);
    std::vector<std::vector<double>> s;
    for (int k = 0; k < 12; ++k) s.push_back(settling(k, r, sigma, random));
    int estimated = 0;
    for (std::size_t k = 3; k < s.size(); ++k)
    {
        const SurfaceChange now = changeBetween(s[k], s[k - 1]);
        if (std::abs(now.mean) <= 10 * meanNoise) continue; // the newest change is the smallest
        ++estimated;
        const double estimate = remainingAfter(s, k), noiseFree = rms(settling(int(k), r, 0, random), steady);
        EXPECT_NEAR(estimate, noiseFree, noiseFree / 3) << "check " << k;
        EXPECT_GT(estimate, now.moved) << "check " << k; // the change alone falls short of the distance
    }
    EXPECT_GE(estimated, 5); // the first checks, where the mode is well above the noise

    std::vector<std::vector<double>> rest;
    for (int k = 0; k < 40; ++k) rest.push_back(settling(1000, r, sigma, random));
    int passed = 0, firstPass = -1;
    for (std::size_t k = 1; k < rest.size() && firstPass < 0; ++k)
    {
        passed = remainingAfter(rest, k) <= 2 * std::sqrt(2.0) * sigma ? passed + 1 : 0;
        if (passed == 2) firstPass = int(k);
    }
    EXPECT_GE(firstPass, 0);
    EXPECT_LT(firstPass, 10);
}

// A surface still rising at a steady rate (no sign of slowing) has no estimate; one that
// overshot (its mean change turned) has its change; so has a jitter, and a case with no column.
TEST(SteadyApproach, NotSlowingOvershootAndFirstChecks)
{
    const auto after = [](std::initializer_list<std::pair<double, double>> changes, long columns = 40) {
        SteadyApproach a;
        for (const auto& [moved, mean] : changes) a.add(moved, mean, columns);
        return a.remaining();
    };
    EXPECT_TRUE(std::isinf(SteadyApproach().remaining()));                // no change yet
    EXPECT_TRUE(std::isinf(after({{0.1, 0.1}})));                         // moving, no ratio yet
    EXPECT_DOUBLE_EQ(after({{0.1, 0.001}}), 0.1);                         // jitter
    EXPECT_TRUE(std::isinf(after({{0.1, 0.1}, {0.1, 0.1}})));             // r = 1
    EXPECT_TRUE(std::isinf(after({{0.1, 0.1}, {0.1, 0.1}, {0.2, 0.2}}))); // growing
    EXPECT_DOUBLE_EQ(after({{0.1, 0.1}, {0.05, -0.04}}), 0.05);           // overshoot
    EXPECT_DOUBLE_EQ(after({{0.1, 0.001}, {0.05, 0.04}}), 0.05);          // moved after a jitter
    EXPECT_DOUBLE_EQ(after({{0.0, 0.0}}, 0), 0.0);                        // no column to compare
}

// Pore water's interpolation (Interpolation.H): each particle's kernel at its own smoothing length.
// Water from free water spread through pores of porosity 0.5 lies on a lattice of spacing
// dp/sqrt(0.5) with h = 1.5 dp/sqrt(0.5) and volumes of mixture m/(phi_w rho) = spacing^2: its
// Shepard sum is that of a lattice at h = 1.5 spacings, 1 within the kernel's 0.5 % lattice error
// (Kernel.LatticeSumIsCloseToOne); the case's h (1.06 spacings) is off by several times that, and
// the free surface (Shepard 0.5) of the lattice lies half a spacing above its top row, within a
// tenth of a spacing. Measured on 2026-12-23: 0.30 % off with the particles' own h, 6.0 % with the
// case's; the surface 0.498-0.500 spacings above the top row (with the case's h the Darcy dam's
// surface RMS was 1.27 % of H1 at dp = 0.5 m, 0.63 % with the particles' own: docs/accuracy.md).
TEST(FunctionObjects, PoreWaterIsInterpolatedWithEachParticlesOwnKernel)
{
    System<2> sys;
    sys.dp = 0.1;
    sys.h = 0.15;
    const double phi = 0.5, s = sys.dp / std::sqrt(phi);
    sys.hMaxOverH = 1.0 / std::sqrt(phi);
    int id = 0;
    for (int i = 0; i < 30; ++i)
        for (int j = 0; j < 20; ++j)
            sys.fluid.add(Vec<2>((i + 0.5) * s, (j + 0.5) * s), Vec<2>::Zero(), 1000.0, 0.0, 10.0, Kind::fluid, id++);
    sys.fluid.use({false, true, false, true});
    for (std::size_t i = 0; i < sys.fluid.size(); ++i)
    {
        sys.fluid.waterFraction[i] = phi;
        sys.fluid.h[i] = sys.h / std::sqrt(phi);
    }
    sys.domainMin = Vec<2>(-1, -1);
    sys.domainMax = Vec<2>(6, 5);
    sys.setUpCellLists(2.0 * sys.h);
    sys.fluidCells.build(sys.fluid.x);
    const auto rates = makeRateEvaluator(SchemeSettings{}, sys);
    double worstOwn = 0.0, worstCase = 0.0;
    for (const Vec<2>& x : {Vec<2>(2.0, 1.2), Vec<2>(2.03, 1.31), Vec<2>(1.77, 0.93), Vec<2>(2.5, 1.5)})
    {
        worstOwn = std::max(worstOwn, std::abs(fluidShepard(sys, *rates, x) - 1.0));
        double atH = 0.0; // the same sum with the case's h for every particle
        for (std::size_t j = 0; j < sys.fluid.size(); ++j)
        {
            const double r = (x - sys.fluid.x[j]).norm();
            if (r < rates->support()) atH += sys.fluid.mixtureVolume(j) * rates->W(r);
        }
        worstCase = std::max(worstCase, std::abs(atH - 1.0));
    }
    EXPECT_LT(worstOwn, 5e-3);
    EXPECT_GT(worstCase, 2.0 * worstOwn) << "the case's h is no worse on this lattice: the test tells nothing";
    const double top = 19.5 * s;
    const auto heights = FreeSurface<2>::surfaceHeights(sys, *rates, {1.5, 2.0, 2.5}, 0.0, 5.0, 0.5);
    for (double y : heights) EXPECT_NEAR(y, top + 0.5 * s, 0.1 * s);
}

// Probes read the particles' field to first order. Water at rest 1 m deep on the lattice of
// dp = 0.1 m over three rows of dummy walls, every particle at the hydrostatic pressure
// rho0 g (1 - y) (the walls' extrapolation continues it below the base) and a velocity linear in
// x and y: a probe must read both exactly (1e-9 relative: rounding) wherever the water spans
// the kernel in two directions, 1 dp under the surface, half a dp above the base, in a corner,
// between lattice points. The Shepard mean reads the centroid of the weights instead: 1 dp under
// the surface it reads more than 3 % high (computed: +5.4 %), the check that the test tells
// something. A single row of water (a sheet) is not fitted: the probe reads its Shepard mean.
TEST(FunctionObjects, ProbesReadALinearFieldExactlyUnderTheSurfaceAndAtWalls)
{
    const double dp = 0.1, rho0 = 1000.0, g = 9.81;
    const auto pressure = [&](const Vec<2>& x) { return rho0 * g * (1.0 - x[1]); };
    const auto velocity = [](const Vec<2>& x) {
        return Vec<2>(0.2 + 0.3 * x[0] - 0.1 * x[1], 0.05 * x[0] + 0.4 * x[1]);
    };
    const auto tank = [&](int rows) {
        System<2> sys;
        sys.dp = dp;
        sys.h = 1.5 * dp;
        for (int j = 0; j < rows; ++j)
            for (int i = 0; i < 20; ++i)
            {
                const Vec<2> x((i + 0.5) * dp, 1.0 - (rows - j - 0.5) * dp);
                sys.fluid.add(x, velocity(x), rho0, pressure(x), rho0 * dp * dp, Kind::fluid, 0);
            }
        for (int j = 1; j <= 3; ++j)
            for (int i = -3; i < 23; ++i)
            {
                const Vec<2> x((i + 0.5) * dp, 1.0 - rows * dp - (j - 0.5) * dp);
                sys.wall.x.push_back(x);
                sys.wall.v.push_back(velocity(x));
                sys.wall.p.push_back(pressure(x));
                sys.wall.rho.push_back(rho0);
                sys.wall.mass.push_back(rho0 * dp * dp);
            }
        sys.domainMin = Vec<2>(-1, -1);
        sys.domainMax = Vec<2>(3, 2);
        sys.setUpCellLists(2.0 * sys.h);
        sys.fluidCells.build(sys.fluid.x);
        return sys;
    };
    System<2> sys = tank(10);
    const auto rates = makeRateEvaluator(SchemeSettings{}, sys);
    for (const Vec<2>& x : {Vec<2>(1.0, 0.9), Vec<2>(1.03, 0.93), Vec<2>(0.97, 0.05), Vec<2>(1.0, 0.5),
                            Vec<2>(0.04, 0.06), Vec<2>(1.96, 0.91)})
    {
        const PointSample<2> s = samplePoint(sys, *rates, x);
        ASSERT_TRUE(s.wet()) << x.transpose();
        EXPECT_NEAR(s.p, pressure(x), 1e-9 * rho0 * g) << x.transpose();
        EXPECT_NEAR((s.U - velocity(x)).norm(), 0.0, 1e-9) << x.transpose();
    }
    // the Shepard mean 1 dp under the surface, for comparison
    const Vec<2> under(1.0, 0.9);
    double sw = 0.0, swp = 0.0;
    for (std::size_t j = 0; j < sys.fluid.size(); ++j)
    {
        const double r = (under - sys.fluid.x[j]).norm();
        if (r >= rates->support()) continue;
        sw += sys.fluid.mass[j] / rho0 * rates->W(r);
        swp += sys.fluid.mass[j] / rho0 * rates->W(r) * sys.fluid.p[j];
    }
    EXPECT_GT(swp / sw, 1.03 * pressure(under)) << "the Shepard mean is as good here: the test tells nothing";

    // one row: no plane to fit; without walls (which would span it) the probe reads the mean
    System<2> sheet = tank(1);
    sheet.wall = {};
    sheet.setUpCellLists(2.0 * sheet.h);
    sheet.fluidCells.build(sheet.fluid.x);
    const Vec<2> on(1.02, 0.95);
    const PointSample<2> s = samplePoint(sheet, *rates, on);
    double w = 0.0, wp = 0.0;
    for (std::size_t j = 0; j < sheet.fluid.size(); ++j)
    {
        const double r = (on - sheet.fluid.x[j]).norm();
        if (r >= rates->support()) continue;
        w += rates->W(r) * sheet.fluid.mass[j] / rho0;
        wp += rates->W(r) * sheet.fluid.mass[j] / rho0 * sheet.fluid.p[j];
    }
    ASSERT_TRUE(s.wet());
    EXPECT_NEAR(s.p, wp / w, 1e-9 * rho0 * g);
}
