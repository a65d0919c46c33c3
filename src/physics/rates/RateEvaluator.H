/*---------------------------------------------------------------------------*\
Description
    One evaluation of the rates d rho/dt and dv/dt of every fluid particle from the current
    state, in the order its parts depend on each other:

        neighbour grid of the water (and which water is within reach of a thin wall)
        pressure of the water from its density (EquationOfState.H)
        state of the boundary conditions' particles (boundaries/BoundaryCondition.H)
        state of the dummy walls (walls/WallPressure.H)
        the fused pass of the pair terms (rates/FluidForces.H)
        the soil seen by the water, and its drag unless the integrator takes it exactly
        (soil/SoilCoupling.H)

    The pass is compiled once per kernel of system/sphSchemes and for the laminar viscosity on or
    off (its off branch is not free: docs/architecture.md); makeRateEvaluator picks the instance.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Divergence.H"
#include "FluidForces.H"
#include "SchemeSettings.H"
#include "SoilCoupling.H"
#include "WallPressure.H"

#include <memory>
#include <string>
#include <variant>

namespace seep {

template<int D>
class RateEvaluator
{
public:
    virtual ~RateEvaluator() = default;
    virtual void evaluate(System<D>& sys) const = 0;
    // The kernel, for post-processing (probes, free surface).
    virtual double W(double r) const = 0;
    virtual double support() const = 0;
    // The rates of water particle i term by term, at the state of the last evaluate() (Divergence.H).
    virtual std::string explain(const System<D>& sys, std::size_t i) const = 0;
};

template<int D, class Kernel, class Terms>
class RateEvaluatorFor final : public RateEvaluator<D>
{
public:
    RateEvaluatorFor(FluidForces<D, Kernel, Terms> forces, bool explicitDrag)
        : forces_(forces), explicitDrag_(explicitDrag)
    {}

    void evaluate(System<D>& sys) const override
    {
        const Kernel& kernel = forces_.kernel;
        sys.fluidCells.build(sys.fluid.x);
        if (!sys.thinWalls.empty()) sys.thinWalls.markNear(sys.fluid.x);
        updateFluidPressure(sys);
        for (const auto& c : sys.conditions) c->imposeState(sys, *this);
        updateWallState(sys, kernel);
        forces_(sys);
        if (sys.hasSoil())
        {
            interpolateSoil(sys, kernel);
            if (explicitDrag_) addDrag(sys); // else the integrator applies it (DragIntegration::exact)
        }
    }
    double W(double r) const override { return forces_.kernel.W(r); }
    double support() const override { return forces_.kernel.support(); }
    std::string explain(const System<D>& sys, std::size_t i) const override
    {
        return explainDivergence(sys, forces_, i);
    }

private:
    FluidForces<D, Kernel, Terms> forces_;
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

template<int D>
std::unique_ptr<RateEvaluator<D>> makeRateEvaluator(const SchemeSettings& s, const System<D>& sys)
{
    using KernelV = std::variant<WendlandC6<D>, WendlandC2<D>, CubicSpline<D>>;
    const double h = sys.h;
    KernelV kernel = s.kernel == KernelType::wendlandC6   ? KernelV(WendlandC6<D>(h))
                     : s.kernel == KernelType::wendlandC2 ? KernelV(WendlandC2<D>(h))
                                                          : KernelV(CubicSpline<D>(h));
    Vec<3> g = Vec<3>::Zero();
    g.template head<D>() = sys.g;
    const TermContext context{s, h, sys.constants.eos, sys.constants.mu, g};
    const bool explicitDrag = s.drag == DragIntegration::explicitEuler;
    return std::visit(
        [&](auto k) -> std::unique_ptr<RateEvaluator<D>> {
            using K = decltype(k);
            const auto make = [&](auto terms) -> std::unique_ptr<RateEvaluator<D>> {
                using T = decltype(terms);
                return std::make_unique<RateEvaluatorFor<D, K, T>>(FluidForces<D, K, T>::make(k, context),
                                                                   explicitDrag);
            };
            // the laminar viscosity's off branch is not free: compiled out where it is off
            // (docs/architecture.md, "The fused pass and its terms")
            if (s.laminarViscosity) return make(WeaklyCompressibleTerms{});
            return make(WithoutTerm<LaminarViscosity, WeaklyCompressibleTerms>{});
        },
        kernel);
}

} // namespace seep
