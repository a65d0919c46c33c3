// One evaluation of the rates d rho/dt and dv/dt of every fluid particle from the current state,
// in the order the terms depend on each other. The kernel and the terms are chosen once, from
// system/sphSchemes, and compiled together into one fused pass (FluidForces).
#pragma once

#include "Divergence.H"
#include "FluidForces.H"
#include "OpenBoundaryState.H"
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

template<int D, class Kernel, class Diffusion, class Laminar, class Artificial>
class RateEvaluatorFor final : public RateEvaluator<D>
{
public:
    RateEvaluatorFor(FluidForces<D, Kernel, Diffusion, Laminar, Artificial> forces, bool explicitDrag)
        : forces_(forces), explicitDrag_(explicitDrag)
    {}

    void evaluate(System<D>& sys) const override
    {
        const Kernel& kernel = forces_.kernel;
        sys.fluidCells.build(sys.fluid.x);
        updateFluidPressure(sys);
        imposeBufferState(sys, kernel);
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
    FluidForces<D, Kernel, Diffusion, Laminar, Artificial> forces_;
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
    using DiffusionV = std::variant<NoDensityDiffusion, MolteniColagrossi, Fourtakas>;
    using LaminarV = std::variant<NoLaminarViscosity, LaminarViscosity>;
    using ArtificialV = std::variant<NoArtificialViscosity, ArtificialViscosity>;

    const double h = sys.h;
    const auto& eos = sys.constants.eos;
    KernelV kernel = s.kernel == KernelType::wendlandC6   ? KernelV(WendlandC6<D>(h))
                     : s.kernel == KernelType::wendlandC2 ? KernelV(WendlandC2<D>(h))
                                                          : KernelV(CubicSpline<D>(h));
    const double deltaHC0 = s.delta * h * eos.c0;
    DiffusionV diffusion = s.diffusion == DiffusionType::none ? DiffusionV(NoDensityDiffusion{})
                           : s.diffusion == DiffusionType::molteniColagrossi
                               ? DiffusionV(MolteniColagrossi{deltaHC0})
                               : DiffusionV(Fourtakas{deltaHC0, eos.rho0 / (eos.c0 * eos.c0)});
    const double eta2 = 0.01 * h * h;
    LaminarV laminar = s.laminarViscosity ? LaminarV(LaminarViscosity{sys.constants.mu, eta2})
                                          : LaminarV(NoLaminarViscosity{});
    ArtificialV artificial = s.artificialAlpha > 0.0
                                 ? ArtificialV(ArtificialViscosity{s.artificialAlpha * eos.c0 * h, eta2})
                                 : ArtificialV(NoArtificialViscosity{});

    return std::visit(
        [&](auto k, auto d, auto l, auto a) -> std::unique_ptr<RateEvaluator<D>> {
            using F = FluidForces<D, decltype(k), decltype(d), decltype(l), decltype(a)>;
            return std::make_unique<RateEvaluatorFor<D, decltype(k), decltype(d), decltype(l), decltype(a)>>(
                F{k, d, l, a}, s.drag == DragIntegration::explicitEuler);
        },
        kernel, diffusion, laminar, artificial);
}

} // namespace seep
