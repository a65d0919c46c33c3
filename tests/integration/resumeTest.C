// A run that stops (at its endTime, by SIGTERM, or killed with SIGKILL at a random instant) and
// is resumed with `startFrom latestTime` ends in the same state, bit for bit, as the run that
// never stopped: the time directory holds everything the next step depends on (the exact time,
// the Verlet scheme's step before as old-time fields U_0, rho_0, drhodtDiffusion_0, the
// buffers' particles and counters), and a kill never leaves half a time directory (nor half a
// line of a postProcessing time series). The case is the Darcy dam tutorial at dp = 0.5 m
// (inlet and outlet buffers, soil) from dry, 12 s; the signals fall at instants scaled by the
// uninterrupted run's own time, so on any machine they land inside the run.
#include "CaseRun.H"

#include <cctype>
#include <chrono>
#include <fstream>
#include <iterator>
#include <random>
#include <thread>

using namespace seep;
using namespace seep::test;

namespace {

constexpr const char* tutorial = "tutorials/seepage/rectangularDamDarcy";

CaseRun makeCase(const std::string& name, const std::string& scheme)
{
    CaseRun c(tutorial, name);
    c.append("system/blockParticlesDict", "dp 0.5;");
    c.append("system/controlDict", "endTime 12;\nwriteInterval 2;\nlogInterval 100000;\nwriteVTK no;");
    c.append("system/sphSchemes", "timeIntegration " + scheme + ";");
    return c;
}

// Empty when every file under a/ has a byte-identical twin under b/, else the first difference.
std::string difference(const fs::path& a, const fs::path& b)
{
    if (!fs::is_directory(a)) return a.string() + " is missing";
    if (!fs::is_directory(b)) return b.string() + " is missing";
    int files = 0;
    for (const auto& e : fs::recursive_directory_iterator(a))
    {
        if (!e.is_regular_file()) continue;
        const fs::path rel = fs::relative(e.path(), a);
        if (!fs::exists(b / rel)) return (b / rel).string() + " is missing";
        const std::string x = CaseRun::readText(e.path()), y = CaseRun::readText(b / rel);
        if (x != y)
        {
            std::size_t at = 0;
            while (at < x.size() && at < y.size() && x[at] == y[at]) ++at;
            const auto line = 1 + std::count(x.begin(), x.begin() + at, '\n');
            return rel.string() + " differs from line " + std::to_string(line);
        }
        ++files;
    }
    return files > 0 ? "" : a.string() + " holds no files";
}

// Wall seconds of a finished seepSphFoam run (its log's last ClockTime; at least 1).
double clockTime(const CaseRun& c)
{
    const std::string line = c.lastLogLine("seepSphFoam", "ExecutionTime");
    const auto at = line.find("ClockTime = ");
    return at == std::string::npos ? 1.0 : std::max(1.0, std::stod(line.substr(at + 12)));
}

// Runs seepSphFoam under `timeout -s SIGNAL DELAY`; returns its exit code (128 + the signal
// when the signal ended it).
int runStopped(const CaseRun& c, const char* signal, double delay)
{
    const std::string cmd = "OMP_NUM_THREADS=1 timeout --preserve-status -s " + std::string(signal) + " " +
                            std::to_string(delay) + " " + SEEPSPH_BIN_DIR + "/seepSphFoam -case " + c.dir().string() +
                            " > " + (c.dir() / "log.stopped").string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs seepSphFoam and sends it SIGNAL as soon as it has written the time directory `time`;
// returns its exit code (128 + the signal when the signal ended it).
int runStoppedAfter(const CaseRun& c, const char* signal, const std::string& time)
{
    const fs::path script = c.dir() / "stopAfter.sh";
    std::ofstream(script) << "OMP_NUM_THREADS=1 " << SEEPSPH_BIN_DIR << "/seepSphFoam -case " << c.dir().string()
                          << " > " << (c.dir() / "log.stopped").string() << " 2>&1 &\npid=$!\nuntil [ -d "
                          << (c.dir() / time).string()
                          << " ]; do kill -0 $pid 2>/dev/null || break; sleep 0.01; done\nkill -" << signal
                          << " $pid 2>/dev/null\nwait $pid\n";
    const int status = std::system(("bash " + script.string()).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Empty when every time-series file under postProcessing/ (probes, flowRate, ...) holds whole
// lines only: it ends with a newline, and every data line has as many fields as the first.
std::string partLine(const fs::path& caseDir)
{
    if (!fs::exists(caseDir / "postProcessing")) return "";
    for (const auto& e : fs::recursive_directory_iterator(caseDir / "postProcessing"))
    {
        // the series lie in postProcessing/<name>/<startTime>/ (freeSurface's .xy are whole files)
        const std::string parent = e.path().parent_path().filename().string();
        if (!e.is_regular_file() || e.path().extension() == ".xy" || parent.empty() ||
            !std::isdigit(static_cast<unsigned char>(parent[0])))
            continue;
        const std::string text = CaseRun::readText(e.path());
        if (!text.empty() && text.back() != '\n') return e.path().string() + " ends inside a line";
        std::istringstream lines(text);
        std::size_t fields = 0;
        for (std::string line; std::getline(lines, line);)
        {
            if (line.empty() || line[0] == '#') continue;
            std::istringstream words(line);
            const auto n = std::size_t(std::distance(std::istream_iterator<std::string>(words), {}));
            if (fields == 0) fields = n;
            if (n != fields) return e.path().string() + ": a line of " + std::to_string(n) + " fields: " + line;
        }
    }
    return "";
}

class Resume : public ::testing::TestWithParam<std::string>
{
protected:
    // The uninterrupted run, in a directory of this test's own: ctest runs each test in its own
    // process, two at a time, and a shared reference directory was rebuilt under a running test.
    CaseRun reference(const std::string& scheme) const
    {
        const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        CaseRun a = makeCase("resumeReference" + test.substr(0, test.find('/')) + scheme, scheme);
        EXPECT_TRUE(a.runs({"seepPotentialFoam", "blockParticles", "seepSphFoam"}));
        return a;
    }
};

} // namespace

TEST_P(Resume, AtEndTimeThenOn)
{
    const CaseRun a = reference(GetParam());
    CaseRun b = makeCase("resumeHalf" + GetParam(), GetParam());
    b.append("system/controlDict", "endTime 6;");
    ASSERT_TRUE(b.runs({"seepPotentialFoam", "blockParticles", "seepSphFoam"}));
    // what a kill inside a write leaves: a hidden, partial directory (ignored, then removed)
    fs::create_directories(b.dir() / ".10.tmp4242");
    fs::copy_file(b.dir() / "6/positions", b.dir() / ".10.tmp4242/positions");
    fs::create_directories(b.dir() / ".6.old4242");
    b.append("system/controlDict", "endTime 12;\nstartFrom latestTime;");
    ASSERT_TRUE(b.runs({"seepSphFoam"}));
    EXPECT_NE(b.log("seepSphFoam").find("Starting from time 6 "), std::string::npos);
    EXPECT_FALSE(fs::exists(b.dir() / ".10.tmp4242"));
    EXPECT_FALSE(fs::exists(b.dir() / ".6.old4242"));
    EXPECT_EQ(difference(a.dir() / "12", b.dir() / "12"), "");
    EXPECT_EQ(difference(a.dir() / "8", b.dir() / "8"), "");
}

TEST_P(Resume, AfterSigterm)
{
    const CaseRun a = reference(GetParam());
    CaseRun b = makeCase("resumeSigterm" + GetParam(), GetParam());
    ASSERT_TRUE(b.runs({"seepPotentialFoam", "blockParticles"}));
    // stopped once it has written time 4 (of 12): mid-run on a machine of any speed or load (a
    // delay of half the reference's clock time came after the end on a loaded machine). Its
    // directory's name has three digits (4.04 for 4.0406...): the resumed run must take the exact
    // time from uniform/solverState (it once took the name's whenever the name was more than
    // 1e-6 off, and went another way)
    b.append("system/controlDict", "timePrecision 3;");
    const int code = runStoppedAfter(b, "TERM", "4");
    ASSERT_EQ(code, 128 + 15) << CaseRun::readText(b.dir() / "log.stopped");
    EXPECT_NE(CaseRun::readText(b.dir() / "log.stopped").find("Stopped by SIGTERM at Time = "), std::string::npos);
    b.append("system/controlDict", "startFrom latestTime;");
    ASSERT_TRUE(b.runs({"seepSphFoam"}));
    EXPECT_EQ(difference(a.dir() / "12", b.dir() / "12"), "");
}

TEST_P(Resume, AfterSigkillAtARandomInstant)
{
    const CaseRun a = reference(GetParam());
    CaseRun b = makeCase("resumeSigkill" + GetParam(), GetParam());
    ASSERT_TRUE(b.runs({"seepPotentialFoam", "blockParticles"}));
    // three kills at random instants, each followed by a resume that is killed again
    std::mt19937 random(std::random_device{}());
    b.append("system/controlDict", "startFrom latestTime;");
    for (int k = 0; k < 3; ++k)
    {
        const double delay = std::uniform_real_distribution<double>(0.1, 0.9)(random) * clockTime(a);
        RecordProperty("kill" + std::to_string(k), std::to_string(delay));
        const int code = runStopped(b, "KILL", delay);
        SCOPED_TRACE("kill " + std::to_string(k) + " after " + std::to_string(delay) + " s, exit " +
                     std::to_string(code));
        for (const auto& t : fs::directory_iterator(b.dir())) // no half-written time directory
        {
            if (!t.is_directory() || t.path().filename().string()[0] == '.' || !fs::exists(t.path() / "positions"))
                continue;
            for (const char* f : {"U", "p", "rho", "mass", "type", "id", "zone", "soilZones"})
                EXPECT_TRUE(fs::exists(t.path() / f)) << t.path() / f;
        }
        EXPECT_EQ(partLine(b.dir()), ""); // nor half a line of a time series
    }
    ASSERT_TRUE(b.runs({"seepSphFoam"}));
    EXPECT_EQ(difference(a.dir() / "12", b.dir() / "12"), "");
}

INSTANTIATE_TEST_SUITE_P(TimeIntegration, Resume, ::testing::Values("Verlet", "symplectic"),
                         [](const auto& info) { return info.param; });
