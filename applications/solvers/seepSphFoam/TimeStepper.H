/*---------------------------------------------------------------------------*\
Description
    One step of seepSphFoam's algorithm: the water sorted by cell every sortInterval steps, the
    boundary levels at the current time, the rates, the adaptive time step (shortened to land on
    the next write time), particle shifting where sphSchemes asks for it (terms/ParticleShifting.H),
    the update (symplectic: predictor, rates at the half step, corrector;
    Verlet: one update), isolated droplets back to rest density, the exchange with the inlet and
    outlet buffers; then the case's time and step count move on. The run and the dry run share it.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Droplets.H"
#include "Exchange.H"
#include "ParticleOrder.H"
#include "ParticleShifting.H"
#include "SolverCase.H"
#include "SymplecticIntegrator.H"
#include "TimeStepControl.H"
#include "VerletIntegrator.H"

namespace seep {

class TimeStepper
{
public:
    explicit TimeStepper(const SolverCase& c)
        : laminar_(c.settings.schemes.laminarViscosity), exactDrag_(c.settings.schemes.drag == DragIntegration::exact),
          symplectic_(c.settings.schemes.timeScheme == TimeScheme::symplectic), shifting_(c.settings.schemes.shifting),
          verlet_(c.oldTimeFields ? VerletIntegrator<2>(c.settings.schemes.verletSteps, c.step, c.lastDeltaT)
                                  : VerletIntegrator<2>(c.settings.schemes.verletSteps))
    {}

    int evaluationsPerStep() const { return symplectic_ ? 2 : 1; }

    struct Step
    {
        TimeStepChoice choice; // the step taken and the limit that set it
        bool writeNow = false; // it ends on a write time
    };

    Step advance(SolverCase& c)
    {
        System<2>& sys = c.sys;
        const double tiny = 1e-12 * std::max(1.0, c.controls.endTime);
        if (c.step % sortInterval == 0) sortByCell(sys);
        for (const auto& condition : sys.conditions) condition->startStep(sys, c.time);
        c.rates->evaluate(sys);
        Step s{chooseTimeStep(c), false};
        const double nextWrite = c.nextWriteTime();
        if (c.time + s.choice.dt >= nextWrite - tiny)
        {
            s.choice.dt = nextWrite - c.time;
            s.writeNow = true;
        }
        else if (c.time + 1.5 * s.choice.dt > nextWrite)
            s.choice.dt = 0.5 * (nextWrite - c.time); // two even steps instead of a sliver

        shiftParticles(sys, shifting_, s.choice.dt, c.rates->support());
        if (symplectic_)
        {
            SymplecticIntegrator<2>::predict(sys, s.choice.dt, exactDrag_);
            c.rates->evaluate(sys);
            SymplecticIntegrator<2>::correct(sys, s.choice.dt, exactDrag_);
        }
        else
            verlet_.step(sys, s.choice.dt, exactDrag_);
        // the step is taken: a divergence the exchange finds (water out of the domain) is at its end
        c.time = s.writeNow ? nextWrite : c.time + s.choice.dt;
        c.lastDeltaT = s.choice.dt;
        ++c.step;
        restoreDropletDensity(sys);
        exchangeAfterStep(sys);
        return s;
    }

private:
    bool laminar_, exactDrag_, symplectic_;
    ShiftingSettings shifting_;

    // The time step at the state just evaluated; a divergence found there is told with its terms.
    TimeStepChoice chooseTimeStep(const SolverCase& c) const
    {
        try
        {
            return selectTimeStep(c.sys, c.controls.timeStep, laminar_, !exactDrag_);
        }
        catch (const DivergenceError& e)
        {
            throw DivergenceError(std::string(e.what()) + ";\n    " + c.rates->explain(c.sys, std::size_t(e.index())),
                                  e.index());
        }
    }
    VerletIntegrator<2> verlet_;
};

} // namespace seep
