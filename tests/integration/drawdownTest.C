// Rapid drawdown (tutorials/seepage/rapidDrawdown at dp = 0.5 m): the Darcy dam starts from its
// steady seepage under a 10 m reservoir; from 2 to 6 s the inlet's level falls to the tail water's
// 2 m. The reservoir must empty through the inlet, follow the level, and the dam drain out of both
// faces, with every particle accounted for.
// Figures quoted below as measured come from the symplectic time integration, the default until
// 2026-12-14; the test passes with Verlet, the default since (docs/accuracy.md).
#include "CaseRun.H"

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace seep;
using namespace seep::test;

namespace {

double waterVolume(const CaseRun& c, const std::string& time) // rest volume m/rho0 of the water
{
    const auto type = readLabelField(c.dir() / time / "type");
    const auto mass = readScalarField(c.dir() / time / "mass");
    double v = 0.0;
    for (std::size_t i = 0; i < type.size(); ++i)
        if (type[i] == 0) v += mass[i] / 1000.0;
    return v;
}

// Mean of the surface heights with x0 < x < x1 at the first freeSurface output at or after t.
double meanSurface(const CaseRun& c, double t, double x0, double x1, double* lowest = nullptr)
{
    fs::path file;
    for (const auto& [te, dir] : CaseRun::writtenTimes(c.dir() / "postProcessing/freeSurface"))
        if (te >= t - 1e-9)
        {
            file = dir / "freeSurface.xy";
            break;
        }
    double sum = 0.0, low = 1e30;
    int n = 0;
    for (const auto& row : CaseRun::readTable(file))
        if (row[0] > x0 && row[0] < x1)
        {
            sum += row[1];
            low = std::min(low, row[1]);
            ++n;
        }
    if (lowest) *lowest = low;
    return n ? sum / n : std::nan("");
}

} // namespace

TEST(RapidDrawdown, ReservoirEmptiesAndDamDrains)
{
    const double dp = 0.5;
    CaseRun c("tutorials/seepage/rapidDrawdown", "rapidDrawdown");
    c.append("system/blockParticlesDict", "dp 0.5;");
    c.append("system/controlDict", "writeInterval 10;\nlogInterval 100000;");
    ASSERT_TRUE(c.runs({"seepPotentialFoam", "blockParticles", "seepSphFoam"}));

    // Every particle accounted for: the water in the domain changed by exactly the volume counted
    // in through the inlet less that counted out (both negative-signed here: the reservoir drains
    // back through the inlet). Measured: 119.75 -> 38.75 m2, -65 - 16 m2.
    const std::string volumes = c.lastLogLine("seepSphFoam", "Volume (per unit width)");
    double in = 0.0, out = 0.0;
    ASSERT_EQ(std::sscanf(volumes.c_str(), "Volume (per unit width) in through inlets %lf m2, out through outlets %lf",
                          &in, &out),
              2)
        << volumes;
    EXPECT_NEAR(waterVolume(c, "60") - waterVolume(c, "0"), in - out, 1e-6);
    EXPECT_LT(in, -40.0) << "the reservoir (8 m x 7 m above the tail water) must have drained through the inlet";

    // The reservoir follows the level: from 20 s on its surface (x from -6 to -1 m) within dp of
    // 2 m (measured 1.84 to 2.04 m; 1.77 m at 10 s, the undershoot of the emptying).
    for (double t : {20.0, 30.0, 40.0, 50.0, 60.0}) EXPECT_NEAR(meanSurface(c, t, -6.0, -1.0), 2.0, dp) << "t = " << t;

    // The dam drains: its mean surface falls between successive outputs from 10 s on (measured
    // 8.00, 7.00, 6.07, 5.19, 4.38, 3.68 m at 10 ... 60 s) and never below the tail water less
    // dp/2 (lowest 2.53 m at 60 s).
    double previous = 1e30;
    for (double t : {10.0, 20.0, 30.0, 40.0, 50.0, 60.0})
    {
        double lowest = 0.0;
        const double s = meanSurface(c, t, 0.0, 5.0, &lowest);
        EXPECT_LT(s, previous) << "t = " << t;
        EXPECT_GT(lowest, 2.0 - 0.5 * dp) << "t = " << t;
        previous = s;
    }
    // ... out of both faces, the two now at the same 2 m: back into the reservoir at x = 0.5 m,
    // on to the tail water at x = 4.5 m, alike within 20 % (measured -0.166 and +0.159 m2/s,
    // 20-60 s means).
    const auto q = CaseRun::readTable(c.dir() / "postProcessing/sectionFlow/0/sectionFlow.dat");
    const double qUp = CaseRun::mean(q, 1, 20.0, 60.0), qDown = CaseRun::mean(q, 3, 20.0, 60.0);
    EXPECT_LT(qUp, 0.0);
    EXPECT_GT(qDown, 0.0);
    EXPECT_NEAR(-qUp, qDown, 0.2 * qDown);
    EXPECT_TRUE(c.nothingLost());

    // seepPotentialFoam's drawdown by finite elements in time (system/seepPotentialDict transient):
    // a line a step in transient.dat, whose flows account for the pore water the dam lost (the
    // backward-Euler balance is exact, to the solver's tolerance: measured 2e-10 of it), and a
    // solution at each write time, the dam draining from its steady surface to the tail water's
    // level (n = 0.5: from 21.6 m2 towards 0.5 x 5 m x 2 m = 5 m2, 5.29 m2 at 60 s).
    const auto fe = CaseRun::readTable(c.dir() / "postProcessing/seepPotentialFoam/transient.dat");
    ASSERT_GT(fe.size(), 60u);
    // time level.upstream level.downstream inflow.upstream inflow.downstream seepageFace storageRate stored
    double net = 0.0;
    for (std::size_t k = 1; k < fe.size(); ++k) net += (fe[k][0] - fe[k - 1][0]) * (fe[k][3] + fe[k][4] - fe[k][5]);
    const double stored0 = fe.front()[7], stored = fe.back()[7];
    EXPECT_NEAR(fe.back()[0], 60.0, 1e-9);
    EXPECT_NEAR(stored - stored0, net, 1e-6 * stored0);
    EXPECT_NEAR(stored0, 21.62, 0.01 * 21.62); // the steady state's (measured 21.638 m2; 21.619 on 0.5 m elements)
    EXPECT_GT(stored, 5.0);
    EXPECT_LT(stored, 6.0);
    for (double t : {0.0, 10.0, 30.0, 60.0})
        EXPECT_TRUE(fs::exists(c.dir() / "postProcessing/seepPotentialFoam" / timeName(t) / "freeSurface.xy")) << t;

    // The run against it (referenceError, interpolated in time): the same steady state before the
    // drawdown, the surface within dp/2 RMS at 0 and 2 s (measured 0.108 and 0.079 m); then this
    // model's dam drains 1/porosity = 2 times slower than the reference's (docs/model.md section 1):
    // its surface stands above it at every output from 4 s on, the most by a quarter of the
    // surface's travel or more (measured 2.38 m at 36-38 s of the 6.4 m travel).
    const auto ref = CaseRun::readTable(c.dir() / "postProcessing/referenceError/0/referenceError.dat");
    ASSERT_GE(ref.size(), 31u);
    double most = 0.0;
    for (const auto& row : ref)
    {
        if (row[0] < 3.0)
            EXPECT_LT(row[1], 0.5 * dp) << "t = " << row[0];
        else
            EXPECT_GT(row[3], 0.0) << "t = " << row[0];
        most = std::max(most, row[3]);
    }
    EXPECT_GT(most, 0.25 * 6.4);

    // The steady solution run again in the same case leaves nothing of the one in time that a
    // later run could take for its reference (referenceError reads head.pvd where there is one).
    std::ofstream(c.dir() / "system/seepPotentialDict")
        << "FoamFile { version 2.0; format ascii; class dictionary; object seepPotentialDict; }\n"
           "method finiteElement;\nmeshSize 0.25;\n";
    ASSERT_TRUE(c.runs({"seepPotentialFoam"}));
    const fs::path written = c.dir() / "postProcessing/seepPotentialFoam";
    EXPECT_TRUE(fs::exists(written / "head.vtu"));
    for (const char* stale : {"head.pvd", "transient.dat", "0", "10", "60"})
        EXPECT_FALSE(fs::exists(written / stale)) << stale;
}
