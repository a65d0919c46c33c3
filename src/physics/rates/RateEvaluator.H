/*---------------------------------------------------------------------------*\
Description
    One evaluation of the rates d rho/dt and dv/dt of every fluid particle from the current
    state, in the order its parts depend on each other:

        neighbour grid of the water (and which water is within reach of a thin wall)
        the soil seen by the water (soil/SoilCoupling.H; pore water: its water fraction and
        smoothing length)
        pressure of the water from its density (EquationOfState.H)
        state of the boundary conditions' particles (boundaries/BoundaryCondition.H)
        state of the dummy walls (walls/WallPressure.H)
        the fused pass of the pair terms (rates/FluidForces.H)
        the soil's drag, unless the integrator takes it exactly (soil/SoilCoupling.H)

    The pass is compiled once per kernel of system/sphSchemes, for the laminar viscosity on or
    off (its off branch is not free: docs/architecture.md) and for pore water or not;
    makeRateEvaluator picks the instance.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Divergence.H"
#include "FluidForces.H"
#include "SchemeSettings.H"
#include "SoilCoupling.H"
#include "WallPressure.H"

#include <memory>
#include <string>
#include <type_traits>

namespace seep {

template<int D>
class RateEvaluator
{
public:
    virtual ~RateEvaluator() = default;
    virtual void evaluate(System<D>& sys) const = 0;
    // The neighbour cells and the soil each water particle sees (its water fraction and, pore
    // water, its smoothing length): evaluate()'s first part, alone for outputs written before the
    // first evaluation.
    virtual void sampleSoil(System<D>& sys) const = 0;
    // The kernel, for post-processing (probes, free surface).
    virtual double W(double r) const = 0;
    virtual double support() const = 0;
    // The same at another smoothing length hp (pore water's own: SoilCoupling.H).
    virtual double W(double r, double hp) const = 0;
    // The rates of water particle i term by term, at the state of the last evaluate() (Divergence.H).
    virtual std::string explain(const System<D>& sys, std::size_t i) const = 0;
};

template<int D, class Kernel, class Terms, bool Pore>
class RateEvaluatorFor final : public RateEvaluator<D>
{
public:
    RateEvaluatorFor(FluidForces<D, Kernel, Terms, Pore> forces, bool explicitDrag)
        : forces_(forces), explicitDrag_(explicitDrag)
    {}

    void evaluate(System<D>& sys) const override
    {
        const Kernel& kernel = forces_.kernel;
        sampleSoil(sys);
        updateFluidPressure(sys);
        for (const auto& c : sys.conditions) c->imposeState(sys, *this);
        updateWallState(sys, kernel);
        forces_(sys);
        if (sys.hasSoil() && explicitDrag_) addDrag(sys); // else the integrator applies it (DragIntegration::exact)
    }
    void sampleSoil(System<D>& sys) const override
    {
        sys.fluidCells.build(sys.fluid.x);
        if (!sys.thinWalls.empty()) sys.thinWalls.markNear(sys.fluid.x);
        if (sys.hasSoil()) interpolateSoil(sys, forces_.kernel);
    }
    double W(double r) const override { return forces_.kernel.W(r); }
    double W(double r, double hp) const override { return forces_.kernel.W(r, 1.0 / hp); }
    double support() const override { return forces_.kernel.support(); }
    std::string explain(const System<D>& sys, std::size_t i) const override
    {
        return explainDivergence(sys, forces_, i);
    }

private:
    FluidForces<D, Kernel, Terms, Pore> forces_;
    bool explicitDrag_;

    static void updateFluidPressure(System<D>& sys)
    {
        auto& f = sys.fluid;
        const auto& eos = sys.constants.eos;
        const long n = long(f.size());
#pragma omp parallel for schedule(static)
        for (long i = 0; i < n; ++i)
            if (f.kind[i] == Kind::fluid) f.p[i] = eos.pressure(f.rho[i]);
    }
};

// The evaluator of one kernel: its instances for the laminar viscosity on or off and for pore
// water or not (compiled in a source of its own per kernel in 2-D: RateEvaluator*.C).
template<int D, class Kernel>
std::unique_ptr<RateEvaluator<D>> makeRateEvaluatorWith(const Kernel& k, const TermContext& context, bool pore,
                                                        bool explicitDrag)
{
    const auto make = [&](auto terms) -> std::unique_ptr<RateEvaluator<D>> {
        using T = decltype(terms);
        if (pore)
        {
            // pore water's continuity and pressure gradient (terms/Continuity.H, PressureGradient.H);
            // no particle shifting (readCaseSettings refuses it with pore water)
            using P = WithoutTerm<ParticleShifting, ReplaceTerm<PressureGradient, PorePressureGradient,
                                                                ReplaceTerm<Continuity, PoreContinuity, T>>>;
            return std::make_unique<RateEvaluatorFor<D, Kernel, P, true>>(
                FluidForces<D, Kernel, P, true>::make(k, context), explicitDrag);
        }
        if constexpr (std::is_same_v<Kernel, WendlandC6<D>>)
            return std::make_unique<RateEvaluatorFor<D, Kernel, T, false>>(
                FluidForces<D, Kernel, T, false>::make(k, context), explicitDrag);
        else // particle shifting with the default kernel only (readSchemes refuses it with the others)
        {
            using S = WithoutTerm<ParticleShifting, T>;
            return std::make_unique<RateEvaluatorFor<D, Kernel, S, false>>(
                FluidForces<D, Kernel, S, false>::make(k, context), explicitDrag);
        }
    };
    // the laminar viscosity's off branch is not free: compiled out where it is off
    // (docs/architecture.md, "The fused pass and its terms")
    if (context.schemes.laminarViscosity) return make(WeaklyCompressibleTerms{});
    return make(WithoutTerm<LaminarViscosity, WeaklyCompressibleTerms>{});
}

template<int D>
std::unique_ptr<RateEvaluator<D>> makeRateEvaluator(const SchemeSettings& s, const System<D>& sys)
{
    const double h = sys.h;
    Vec<3> g = Vec<3>::Zero();
    g.template head<D>() = sys.g;
    const TermContext context{s, h, sys.constants.eos, sys.constants.mu, g};
    const bool explicitDrag = s.drag == DragIntegration::explicitEuler, pore = sys.poreWater();
    // the kernel's gradient normalised on the particles' lattice (Kernel.H), at dp = h / hOverDp
    const auto make = [&](auto kernel) {
        kernel.normaliseGradientOnLattice(h / s.hOverDp);
        return makeRateEvaluatorWith<D>(kernel, context, pore, explicitDrag);
    };
    switch (s.kernel)
    {
    case KernelType::wendlandC6:
        return make(WendlandC6<D>(h));
    case KernelType::wendlandC2:
        return make(WendlandC2<D>(h));
    case KernelType::cubicSpline:
        break;
    }
    return make(CubicSpline<D>(h));
}

// The 2-D evaluators are compiled once, a kernel a source (RateEvaluatorWendlandC6.C, ...: the
// pass's instances take most of a program's build otherwise, and apart they build in parallel).
extern template std::unique_ptr<RateEvaluator<2>> makeRateEvaluatorWith<2>(const WendlandC6<2>&, const TermContext&,
                                                                           bool, bool);
extern template std::unique_ptr<RateEvaluator<2>> makeRateEvaluatorWith<2>(const WendlandC2<2>&, const TermContext&,
                                                                           bool, bool);
extern template std::unique_ptr<RateEvaluator<2>> makeRateEvaluatorWith<2>(const CubicSpline<2>&, const TermContext&,
                                                                           bool, bool);

} // namespace seep
