// A run that diverges (the tank at ten times its stable Courant number) stops with exit code 2,
// says so with the particle, the time and the term that blew up, and leaves the last good state and the failing one in
// divergence/ (time directories and .vtp frames) without touching the case's time directories.
#include "CaseRun.H"

#include <algorithm>
#include <cctype>
#include <cmath>

using namespace seep;
using namespace seep::test;

namespace {
struct TimeDirectoryFiles
{
    double time;
    fs::path path;
};
} // namespace

TEST(Divergence, StopsAndWritesTheLastGoodAndTheFailingState)
{
    CaseRun c("tutorials/hydrostatic/tank", "divergence");
    c.append("system/blockParticlesDict", "dp 0.1;");
    c.append("system/controlDict", "endTime 5;\nwriteInterval 1;\nmaxCo 2;\nmaxForceCo 2;");
    ASSERT_TRUE(c.runs({"blockParticles"}));
    ASSERT_EQ(c.run("seepSphFoam"), 2) << c.log("seepSphFoam");
    const std::string log = c.log("seepSphFoam");
    EXPECT_NE(log.find("the solution diverged"), std::string::npos) << log;
    EXPECT_NE(log.find("Diverged at Time = "), std::string::npos) << log;
    // the particle, its state and the term that blew up
    EXPECT_NE(log.find("the solution diverged:\n    at Time = "), std::string::npos) << log;
    EXPECT_NE(log.find("outside the band rho0 (1 +- 0.3) of weak compressibility"), std::string::npos) << log;
    EXPECT_NE(log.find("the largest term of its acceleration is the pressure gradient (water)"), std::string::npos)
        << log;

    std::vector<TimeDirectoryFiles> dirs;
    for (const auto& e : fs::directory_iterator(c.dir() / "divergence"))
        if (e.is_directory()) dirs.push_back({std::stod(e.path().filename().string()), e.path()});
    ASSERT_EQ(dirs.size(), 2u) << "expected the last good and the failing state";
    std::sort(dirs.begin(), dirs.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
    EXPECT_TRUE(fs::exists(c.dir() / "divergence/lastGood.vtp"));
    EXPECT_TRUE(fs::exists(c.dir() / "divergence/failing.vtp"));

    // the last good state passed the divergence check: finite, and every water density within
    // 30 % of rho0 = 1000 (Divergence.H); the failing one did not
    const auto bad = [](const fs::path& dir) {
        const auto rho = readScalarField(dir / "rho");
        const auto U = readVectorField(dir / "U");
        const auto type = readLabelField(dir / "type");
        long n = 0;
        for (std::size_t i = 0; i < rho.size(); ++i)
            if (type[i] == 0)
                n += !(std::abs(rho[i] / 1000.0 - 1.0) <= 0.3 && std::isfinite(U[i][0]) && std::isfinite(U[i][1]));
        return n;
    };
    EXPECT_EQ(bad(dirs[0].path), 0);
    EXPECT_GT(bad(dirs[1].path), 0);
    // the case's own time directories: only those written before the divergence
    for (const auto& e : fs::directory_iterator(c.dir()))
    {
        if (!e.is_directory() || !std::isdigit(static_cast<unsigned char>(e.path().filename().string()[0]))) continue;
        EXPECT_LT(std::stod(e.path().filename().string()), dirs[1].time);
    }
}
