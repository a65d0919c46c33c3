#include "RunLog.H"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

namespace seep {

namespace {

struct Counts
{
    long fluid = 0, inlet = 0, outlet = 0;
};

Counts count(const System<2>& sys)
{
    Counts c;
    for (Kind k : sys.fluid.kind)
    {
        if (k == Kind::fluid)
            ++c.fluid;
        else if (k == Kind::inlet)
            ++c.inlet;
        else
            ++c.outlet;
    }
    return c;
}

// Every particle, as DualSPHysics counts them for particle-steps.
double allParticles(const System<2>& sys) { return double(sys.fluid.size() + sys.wall.size() + sys.soil.size()); }

} // namespace

RunLog::RunLog(double startTime, double endTime, int evaluationsPerStep)
    : start_(startTime), end_(endTime), evaluationsPerStep_(evaluationsPerStep),
      wall0_(std::chrono::steady_clock::now()), lastProgress_(wall0_), cpu0_(std::clock()),
      terminal_(isatty(STDERR_FILENO) != 0)
{}

double RunLog::executionTime() const { return double(std::clock() - cpu0_) / CLOCKS_PER_SEC; }

double RunLog::clockTime() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
}

void RunLog::step(double time, long step, double dt, const char* limit, const System<2>& sys)
{
    const Counts c = count(sys);
    const auto& k = sys.counters;
    std::cout << "Time = " << std::setprecision(8) << time << "  (step " << step << ")\n"
              << "deltaT = " << std::setprecision(6) << dt << "  limited by " << limit << '\n'
              << "Particles: fluid " << c.fluid << "  inlet " << c.inlet << "  outlet " << c.outlet << "  wall "
              << sys.wall.size() << "  soil " << sys.soil.size() << "\n"
              << "Buffers: particles released " << k.emitted << "  removed at the far end " << k.removed
              << "  left the domain " << k.lost << "  into walls " << k.intoWalls << "  kept out of walls "
              << k.keptOutOfWalls;
    if (k.drained > 0) std::cout << "  into drains " << k.drained;
    if (k.keptOffPiles > 0) std::cout << "  kept off sheet piles " << k.keptOffPiles;
    std::cout << '\n'
              << std::fixed << std::setprecision(2) << "ExecutionTime = " << executionTime()
              << " s  ClockTime = " << std::setprecision(0) << std::round(clockTime()) << " s\n\n"
              << std::defaultfloat << std::setprecision(6);
    std::cout.flush();
}

void RunLog::advanced(double time, const System<2>& sys)
{
    ++steps_;
    particleSteps_ += allParticles(sys);
    if (!terminal_) return;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - lastProgress_).count() < 0.5) return;
    lastProgress_ = now;
    const double done = (time - start_) / (end_ - start_);
    const double elapsed = clockTime();
    const double left = done > 0.0 ? elapsed * (1.0 - done) / done : 0.0;
    std::fprintf(stderr, "\r  t = %.4g / %.4g s  %5.1f %%  elapsed %.0f s  left ~%.0f s   ", time, end_, 100.0 * done,
                 elapsed, left);
    std::fflush(stderr);
}

void RunLog::summary(double time, long steps, const System<2>& sys)
{
    if (terminal_) std::fprintf(stderr, "\n");
    const auto& k = sys.counters;
    std::cout << "End of run at Time = " << time << " after " << steps << " steps\n";
    // the water's masses differ particle by particle (rho dp^2 at its depth): enough digits that
    // the balance against the particles' volumes closes to round-off (drawdownTest.C)
    const auto precision = std::cout.precision(10);
    std::cout << "Volume (per unit width) in through inlets " << k.volumeIn << " m2, out through outlets "
              << (k.drained > 0 ? "and drains " : "") << k.volumeOut << " m2\n";
    std::cout.precision(precision);
    const double wall = clockTime();
    if (steps_ > 0 && wall > 0.0)
    {
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        const double peakBytes = 1024.0 * double(usage.ru_maxrss); // kB on Linux
        std::cout << std::setprecision(3) << "Performance: " << steps_ << " steps, " << particleSteps_ / wall * 1e-6
                  << " million particle-steps/s (" << evaluationsPerStep_ << " rate evaluation"
                  << (evaluationsPerStep_ > 1 ? "s" : "") << " a step), " << std::lround(wall / double(steps_) * 1e6)
                  << " us a step, " << omp_get_max_threads() << " thread" << (omp_get_max_threads() > 1 ? "s" : "")
                  << "; peak memory " << peakBytes / 1048576.0 << " MB, " << std::lround(peakBytes / allParticles(sys))
                  << " bytes a particle\n"
                  << "Output: " << writes_ << " write" << (writes_ == 1 ? "" : "s") << " in " << writeSeconds_ << " s, "
                  << 100.0 * writeSeconds_ / wall << " % of the wall time\n";
    }
    std::cout << std::fixed << std::setprecision(2) << "ExecutionTime = " << executionTime()
              << " s  ClockTime = " << std::setprecision(0) << std::round(clockTime()) << " s\n\nEnd\n"
              << std::defaultfloat << std::setprecision(6);
}

} // namespace seep
