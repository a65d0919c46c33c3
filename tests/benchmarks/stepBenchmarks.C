// Google Benchmark of the time step's parts on the dam break (DamBreakSystem.H), for water
// particle counts 1e4 .. 1e6 and 1 or 2 threads: the neighbour grid, one rate evaluation, the
// integrator's update, and a whole step of each time integrator (as seepSphFoam's loop does it).
// Counters: particle-steps per second (Mps: millions) and ns per particle-step (ns/ps; one
// "step" being one call of the benchmarked part; Google Benchmark appends "/s" or "s" to both).
//   build/bin/stepBenchmarks --benchmark_filter=VerletStep
#include "DamBreakSystem.H"
#include "Droplets.H"
#include "Exchange.H"
#include "ParticleOrder.H"
#include "SymplecticIntegrator.H"
#include "TimeStepControl.H"
#include "VerletIntegrator.H"

#include <benchmark/benchmark.h>
#include <omp.h>

using namespace seep;
using namespace seep::bench;

namespace {

void perParticleStep(benchmark::State& state, std::size_t particles)
{
    const double work = double(particles) * double(state.iterations());
    state.counters["Mps"] = benchmark::Counter(work * 1e-6, benchmark::Counter::kIsRate);
    state.counters["ns/ps"] =
        benchmark::Counter(work * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["particles"] = double(particles);
}

DamBreak setUp(const benchmark::State& state, TimeScheme scheme = TimeScheme::verlet)
{
    omp_set_num_threads(int(state.range(1)));
    DamBreak d = damBreakSystem(state.range(0), scheme);
    d.rates->evaluate(d.sys);
    return d;
}

void cellList(benchmark::State& state)
{
    DamBreak d = setUp(state);
    for (auto _ : state)
    {
        d.sys.fluidCells.build(d.sys.fluid.x);
        benchmark::DoNotOptimize(d.sys.fluidCells.order().data());
    }
    perParticleStep(state, d.sys.fluid.size());
}

void rateEvaluation(benchmark::State& state)
{
    DamBreak d = setUp(state);
    for (auto _ : state) d.rates->evaluate(d.sys);
    perParticleStep(state, d.sys.fluid.size());
}

void verletUpdate(benchmark::State& state)
{
    DamBreak d = setUp(state);
    VerletIntegrator<2> verlet(40);
    const double dt = 1e-9; // the particles barely move: the same state every iteration
    for (auto _ : state) verlet.step(d.sys, dt, false);
    perParticleStep(state, d.sys.fluid.size());
}

// The sort by cell that seepSphFoam makes every sortInterval steps (ParticleOrder.H).
void sortParticles(benchmark::State& state)
{
    DamBreak d = setUp(state);
    for (auto _ : state) sortByCell(d.sys);
    perParticleStep(state, d.sys.fluid.size());
}

// seepSphFoam's step without output: rates, time step, update, droplets, buffers (the sort,
// once every sortInterval steps, is sortParticles' figure divided by that interval).
void wholeStep(benchmark::State& state, TimeScheme scheme)
{
    DamBreak d = setUp(state, scheme);
    System<2>& sys = d.sys;
    VerletIntegrator<2> verlet(40);
    const TimeStepCoefficients coefficients;
    for (auto _ : state)
    {
        d.rates->evaluate(sys);
        const double dt = selectTimeStep(sys, coefficients, true, true).dt;
        if (scheme == TimeScheme::verlet)
            verlet.step(sys, dt, false);
        else
        {
            SymplecticIntegrator<2>::predict(sys, dt, false);
            d.rates->evaluate(sys);
            SymplecticIntegrator<2>::correct(sys, dt, false);
        }
        restoreDropletDensity(sys);
        exchangeAfterStep(sys);
    }
    perParticleStep(state, sys.fluid.size());
}

void verletStep(benchmark::State& state) { wholeStep(state, TimeScheme::verlet); }
void symplecticStep(benchmark::State& state) { wholeStep(state, TimeScheme::symplectic); }

void sizesAndThreads(benchmark::internal::Benchmark* b)
{
    for (int threads : {1, 2})
        for (long n : {10000L, 30000L, 100000L, 300000L, 1000000L}) b->Args({n, threads});
    b->ArgNames({"N", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

} // namespace

BENCHMARK(cellList)->Apply(sizesAndThreads);
BENCHMARK(rateEvaluation)->Apply(sizesAndThreads);
BENCHMARK(verletUpdate)->Apply(sizesAndThreads);
BENCHMARK(sortParticles)->Apply(sizesAndThreads);
BENCHMARK(verletStep)->Apply(sizesAndThreads);
BENCHMARK(symplecticStep)->Apply(sizesAndThreads);

BENCHMARK_MAIN();
