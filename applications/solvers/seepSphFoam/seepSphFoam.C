// seepSphFoam: transient free-surface seepage through fixed saturated soil with weakly
// compressible SPH (mixture theory; the model in docs/model.md).
//
// Each step (TimeStepper.H): rates at the current state -> adaptive time step -> either the
// symplectic predictor, rates at the half step and corrector, or one Verlet update -> exchange
// with the inlet/outlet buffers; then function objects, writing, the log.
#include "Arguments.H"
#include "RunLog.H"
#include "SolverCase.H"
#include "SteadyState.H"
#include "TimeStepper.H"

#include <chrono>
#include <cmath>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include <omp.h>
#include <sys/resource.h>

using namespace seep;

namespace {

// SIGINT or SIGTERM: finish the step, write it, stop (OpenFOAM's writeNow habit).
volatile std::sig_atomic_t stopSignal = 0;
extern "C" void requestStop(int signal) { stopSignal = signal; }

// A run that would take weeks is more likely a mistake (endTime in ms, dp a tenth of what was
// meant) than a plan: warned after the first step, from its time step and the measured cost of a
// particle-step (about 500 ns a rate evaluation on one core, docs/performance.md).
void warnIfAbsurdlyLong(const SolverCase& c, const TimeStepper::Step& first, int evaluationsPerStep, bool dryRun)
{
    if (c.controls.stopAt == StopAt::steadyState) return; // endTime is only its cap
    const double steps = (c.controls.endTime - c.time) / first.choice.dt;
    const double seconds = steps * double(c.sys.fluid.size()) * evaluationsPerStep * 500e-9 / omp_get_max_threads();
    const double week = 7 * 86400.0;
    if (!(seconds > week)) return;
    std::ostringstream m;
    m << std::setprecision(3) << "endTime " << c.controls.endTime << " s at the first time step " << first.choice.dt
      << " s (limited by " << first.choice.limit << ") is about " << steps << " steps, at least " << seconds / 86400.0
      << " days on " << omp_get_max_threads() << " thread(s): check endTime, dp and the time-step limits "
      << "(maxCo, maxDeltaT, ... in system/controlDict)"
      << (dryRun ? "" : "; seepSphFoam -dryRun times a few steps on this machine");
    warnInput((c.caseDir / "system/controlDict").string(), 0, m.str());
}

// -dryRun: the case read and its particles built (from the start time directory, or from
// system/blockParticlesDict when there is none yet), a few steps taken in memory to time them;
// prints what the run would be and writes nothing.
int dryRun(SolverCase& c)
{
    TimeStepper stepper(c);
    const System<2>& sys = c.sys;
    long buffers = 0;
    for (Kind k : sys.fluid.kind) buffers += k != Kind::fluid;
    const long all = long(sys.fluid.size() + sys.wall.size() + sys.soil.size());
    std::cout << "Dry run (nothing is written)\n"
              << "Particles from " << c.startName << ": " << long(sys.fluid.size()) - buffers << " water, " << buffers
              << " inlet/outlet buffer, " << sys.wall.size() << " wall, " << sys.soil.size() << " soil; " << all
              << " in all; dp = " << sys.dp << " m, h = " << sys.h << " m, c0 = " << sys.constants.eos.c0 << " m/s\n";
    const auto first = stepper.advance(c);
    std::cout << "First time step " << first.choice.dt << " s, limited by " << first.choice.limit << '\n';
    warnIfAbsurdlyLong(c, first, stepper.evaluationsPerStep(), true);
    // time steps for at least 2 s of wall time or 1000 steps, whichever comes first
    const auto t0 = std::chrono::steady_clock::now();
    const double simulated0 = c.time;
    long steps = 0;
    double wall = 0.0;
    while (c.time < c.controls.endTime && steps < 1000 && wall < 2.0)
    {
        stepper.advance(c);
        ++steps;
        wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    const double left = c.controls.endTime - simulated0;
    const double dtMean = steps > 0 ? (c.time - simulated0) / double(steps) : first.choice.dt;
    const double stepsLeft = left > 0.0 ? left / dtMean : 0.0;
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double peak = 1024.0 * double(usage.ru_maxrss);
    std::cout << std::setprecision(3) << "Memory: peak " << peak / 1048576.0 << " MB so far, "
              << std::lround(peak / double(all)) << " bytes a particle\n"
              << "Estimate to endTime " << c.controls.endTime << " s: about " << std::llround(stepsLeft)
              << " steps (mean step " << dtMean << " s over the " << steps << " timed), "
              << (steps > 0 ? stepsLeft * wall / double(steps) : 0.0) << " s of wall time with "
              << omp_get_max_threads() << " thread" << (omp_get_max_threads() > 1 ? "s" : "")
              << " (at the first steps' time step and particle count: both may change as the flow develops)\n\nEnd\n";
    return 0;
}

int run(const Arguments& args)
{
    SolverCase c(args.caseDir,
                 args.dryRun ? SolverCase::Start::blocksIfNoTimeDirectory : SolverCase::Start::timeDirectory);
    if (args.dryRun) return dryRun(c);
    System<2>& sys = c.sys;
    const auto& controls = c.controls;
    TimeStepper stepper(c);
    std::optional<SteadyState> steady;
    if (controls.stopAt == StopAt::steadyState) steady.emplace(controls.steadyState, c.time, sys);

    std::cout << "Starting from time " << c.startName << " with " << sys.fluid.size() << " water, " << sys.wall.size()
              << " wall and " << sys.soil.size() << " soil particles; h = " << sys.h
              << " m, c0 = " << sys.constants.eos.c0 << " m/s\n";
    if (const auto& sh = c.settings.schemes.shifting; sh.coefficient > 0.0)
        std::cout << "Particle shifting: coefficient " << sh.coefficient << ", surface below " << sh.surface
                  << " of a full kernel's divergence, at most " << sh.maxShift << " h a step\n";
    std::cout << '\n';
    RunLog log(c.time, controls.endTime, stepper.evaluationsPerStep());
    if (c.step == 0)
    {
        // pore water's kernels follow the soil: sampled before the start's outputs read them (the
        // first evaluation finds the same)
        if (sys.poreWater()) c.rates->sampleSoil(sys);
        log.output([&] { c.writeVtk(); });
        c.executeFunctions(true);
    }

    std::signal(SIGINT, requestStop);
    std::signal(SIGTERM, requestStop);
    const double tiny = 1e-12 * std::max(1.0, controls.endTime);
    while (c.time < controls.endTime - tiny)
    {
        TimeStepper::Step step;
        try
        {
            step = stepper.advance(c);
        }
        catch (const DivergenceError& e)
        {
            const auto dir = c.writeDivergence();
            std::ostringstream at;
            at << "at Time = " << std::setprecision(9) << c.time << ", ";
            std::cout << "Diverged at Time = " << c.time
                      << ": the state at the start of the last step (Time = " << c.time - c.lastDeltaT
                      << ") and the failing one are in " << dir.string()
                      << " (time directories, lastGood.vtp, failing.vtp)\n\n";
            throw DivergenceError(at.str() + e.what(), e.index());
        }
        if (c.step == c.startStep() + 1) warnIfAbsurdlyLong(c, step, stepper.evaluationsPerStep(), false);
        c.executeFunctions();
        const bool steadyNow = steady && steady->reached(c.time, sys, *c.rates, std::cout);
        if (step.writeNow || steadyNow) log.output([&] { c.writeTime(); });
        if (c.step % controls.logInterval == 0 || step.writeNow || steadyNow)
            log.step(c.time, c.step, step.choice.dt, step.choice.limit, sys);
        log.advanced(c.time, sys);
        if (steadyNow)
        {
            std::cout << "Steady state reached at Time = " << c.time << " (stopAt steadyState)\n\n";
            break;
        }
        if (stopSignal)
        {
            if (!step.writeNow) log.output([&] { c.writeTime(); });
            std::cout << "Stopped by " << (stopSignal == SIGINT ? "SIGINT" : "SIGTERM") << " at Time = " << c.time
                      << ": written; continue with startFrom latestTime (system/controlDict)\n\n";
            log.summary(c.time, c.step, sys);
            return 128 + stopSignal;
        }
    }
    log.summary(c.time, c.step, sys);
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    return runApplicationMain(
        argc, argv, "seepSphFoam",
        "Transient free-surface seepage through fixed saturated soil with SPH.\n"
        "Reads system/, constant/ and the start time directory of the case.\n"
        "-dryRun: read and check everything, build the particles (from\n"
        "system/blockParticlesDict if there is no time directory yet), time a few\n"
        "steps in memory, print the particle counts, memory, first time step and\n"
        "its limit, and the estimated run time; write nothing.",
        [](const Arguments& args) {
            try
            {
                return run(args);
            }
            catch (const DivergenceError& e)
            {
                std::cerr << "\n--> seepSph FATAL ERROR: the solution diverged:\n    " << e.what() << "\n\n";
                return 2;
            }
        },
        "", true);
}
