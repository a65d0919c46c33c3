// Runs a case end to end for an integration test: copies a case (a tutorial or one under
// tests/integration/cases) to a scratch directory of the build tree, lets the test override
// dictionary entries (appended entries win, OpenFOAM's rule for duplicate keywords), runs the
// real applications and reads their output back.
#pragma once

#include "FieldFile.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace seep::test {

namespace fs = std::filesystem;

class CaseRun
{
public:
    // `source` relative to the source tree, e.g. "tutorials/hydrostatic/tank"
    CaseRun(const std::string& source, const std::string& name) : dir_(fs::path(SEEPSPH_TEST_SCRATCH) / name)
    {
        fs::remove_all(dir_);
        fs::create_directories(dir_.parent_path());
        fs::copy(fs::path(SEEPSPH_SOURCE_DIR) / source, dir_, fs::copy_options::recursive);
        mergeBaseCase();
    }

    const fs::path& dir() const { return dir_; }

    // A variant tutorial (a file baseCase naming another, relative to tutorials/) gets the base's
    // dictionaries it does not hold, as etc/RunFunctions' mergeBaseCase does for its scripts.
    void mergeBaseCase() const
    {
        if (!fs::exists(dir_ / "baseCase")) return;
        std::string base;
        std::ifstream(dir_ / "baseCase") >> base;
        const fs::path from = fs::path(SEEPSPH_SOURCE_DIR) / "tutorials" / base;
        ASSERT_TRUE(fs::is_directory(from / "system")) << "baseCase names no case: " << from;
        for (const char* d : {"system", "constant"})
        {
            fs::create_directories(dir_ / d);
            for (const auto& f : fs::directory_iterator(from / d))
                if (f.is_regular_file() && !fs::exists(dir_ / d / f.path().filename()))
                    fs::copy_file(f.path(), dir_ / d / f.path().filename());
        }
    }

    void append(const std::string& file, const std::string& text) const
    {
        std::ofstream out(dir_ / file, std::ios::app);
        out << '\n' << text << '\n';
    }

    // Replaces the one occurrence of `from` in the case file by `to`; a missing `from` fails the test.
    void replace(const std::string& file, const std::string& from, const std::string& to) const
    {
        std::string text = readText(dir_ / file);
        const auto at = text.find(from);
        ASSERT_NE(at, std::string::npos) << "'" << from << "' not found in " << file;
        text.replace(at, from.size(), to);
        std::ofstream(dir_ / file) << text;
    }

    // Runs an application on the case; returns its exit code. Output goes to log.<app>. One
    // OpenMP thread: ctest runs two tests at once on two cores, and libgomp's spinning threads
    // slowed each run tenfold when four shared them.
    int run(const std::string& app) const
    {
        const std::string cmd = "OMP_NUM_THREADS=1 " + std::string(SEEPSPH_BIN_DIR) + "/" + app + " -case " +
                                dir_.string() + " > " + (dir_ / ("log." + app)).string() + " 2>&1";
        const int status = std::system(cmd.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    std::string log(const std::string& app) const { return readText(dir_ / ("log." + app)); }

    // seepSphFoam's final counts: nothing left the domain, nothing was removed inside a wall or
    // had to be put back out of one.
    ::testing::AssertionResult nothingLost() const
    {
        const std::string counts = lastLogLine("seepSphFoam", "Buffers:");
        if (counts.find("left the domain 0  into walls 0  kept out of walls 0") != std::string::npos)
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "final counts: " << counts;
    }

    // Runs the applications in order and stops at the first that fails; its log is the message.
    ::testing::AssertionResult runs(std::initializer_list<const char*> apps) const
    {
        for (const char* app : apps)
            if (run(app) != 0) return ::testing::AssertionFailure() << app << " failed:\n" << log(app);
        return ::testing::AssertionSuccess();
    }

    // The last line of log.APP that starts with `prefix` (e.g. seepSphFoam's final "Buffers:"
    // counts), empty if none.
    std::string lastLogLine(const std::string& app, const std::string& prefix) const
    {
        std::istringstream in(log(app));
        std::string line, last;
        while (std::getline(in, line))
            if (line.rfind(prefix, 0) == 0) last = line;
        return last;
    }

    static std::string readText(const fs::path& file)
    {
        std::ifstream in(file);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }

    // A function object's time directories under `dir` (postProcessing/<name>), by time: the
    // time each directory's name reads and its path.
    static std::vector<std::pair<double, fs::path>> writtenTimes(const fs::path& dir)
    {
        std::vector<std::pair<double, fs::path>> times;
        for (const auto& e : fs::directory_iterator(dir))
            times.emplace_back(std::stod(e.path().filename().string()), e.path());
        std::sort(times.begin(), times.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        return times;
    }

    // Numeric rows of a whitespace-separated table, `#` lines skipped, `(`/`)` removed.
    static std::vector<std::vector<double>> readTable(const fs::path& file)
    {
        std::vector<std::vector<double>> rows;
        std::ifstream in(file);
        std::string line;
        while (std::getline(in, line))
        {
            if (line.empty() || line[0] == '#') continue;
            for (char& c : line)
                if (c == '(' || c == ')') c = ' ';
            std::istringstream s(line);
            std::vector<double> row;
            std::string word; // read as words: streams stop at "nan", std::stod takes it
            while (s >> word)
            {
                try
                {
                    row.push_back(std::stod(word));
                }
                catch (const std::exception&)
                {
                    break;
                }
            }
            if (!row.empty()) rows.push_back(row);
        }
        return rows;
    }

    // Mean of column `col` over the rows with time (column 0) in [t0, t1].
    static double mean(const std::vector<std::vector<double>>& rows, std::size_t col, double t0, double t1)
    {
        double sum = 0.0;
        int n = 0;
        for (const auto& r : rows)
            if (r[0] >= t0 && r[0] <= t1 && col < r.size())
            {
                sum += r[col];
                ++n;
            }
        EXPECT_GT(n, 0) << "no rows between " << t0 << " and " << t1;
        return n ? sum / n : std::nan("");
    }

    // A value of seepPotentialFoam's seepage.dat (`key value` lines).
    double steadyValue(const std::string& key) const
    {
        std::ifstream in(dir_ / "postProcessing/seepPotentialFoam/seepage.dat");
        std::string line;
        while (std::getline(in, line))
        {
            std::istringstream s(line);
            std::string k;
            double v;
            if (s >> k >> v && k == key) return v;
        }
        ADD_FAILURE() << "no " << key << " in seepage.dat";
        return std::nan("");
    }

private:
    fs::path dir_;
};

} // namespace seep::test
