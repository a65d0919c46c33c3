// The fused neighbour pass over fluid particles: continuity with density diffusion and the
// momentum equation (pressure, viscosity) from fluid and wall neighbours, plus gravity.
// Each term is its own small type (terms/); a term the case does not use is a No... type whose
// add() is empty, so it costs nothing. visitPairs sets up every pair once; the pass adds all
// terms to one sum, explain() each to its own (to say which term blew up, Divergence.H).
#pragma once

#include "System.H"
#include "terms/Continuity.H"
#include "terms/DensityDiffusion.H"
#include "terms/PressureGradient.H"
#include "terms/Viscosity.H"

#include <cmath>
#include <type_traits>

namespace seep {

// The rates of one particle term by term.
template<int D>
struct TermRates
{
    double continuity = 0.0, diffusion = 0.0, wallContinuity = 0.0; // parts of d rho/dt
    double wallLimit = 0.0; // what wallLimited took away (water leaving a wall below rho0)
    Vec<D> pressure = Vec<D>::Zero(), wallPressure = Vec<D>::Zero(); // parts of dv/dt
    Vec<D> laminar = Vec<D>::Zero(), artificial = Vec<D>::Zero(), gravity = Vec<D>::Zero();
};

template<int D, class Kernel, class Diffusion, class Laminar, class Artificial>
struct FluidForces
{
    Kernel kernel;
    Diffusion diffusion;
    Laminar laminar;
    Artificial artificial;

    using FromFluid = std::false_type;
    using FromWall = std::true_type;

    // Calls visit(P, FromFluid()) for every fluid neighbour of a within the support, then
    // afterFluid(), then visit(P, FromWall()) for every wall neighbour. False when a has none.
    template<class Visit, class AfterFluid>
    bool visitPairs(const System<D>& sys, int a, Visit&& visit, AfterFluid&& afterFluid) const
    {
        const auto& f = sys.fluid;
        const auto& w = sys.wall;
        const double support2 = kernel.support() * kernel.support();
        const Vec<D> g = sys.g;
        Pair<D> P;
        P.rhoa = f.rho[a];
        P.invRhoa = 1.0 / f.rho[a];
        P.pOverRho2a = f.p[a] * P.invRhoa * P.invRhoa;
        const Vec<D> xa = f.x[a], va = f.v[a];
        bool alone = true;

        sys.fluidCells.forEachCandidate(xa, [&](int b) {
            if (b == a) return;
            P.r = xa - f.x[b];
            P.r2 = P.r.squaredNorm();
            if (P.r2 >= support2) return;
            alone = false;
            P.gradW = kernel.F(std::sqrt(P.r2)) * P.r;
            P.mb = f.mass[b];
            P.rhob = f.rho[b];
            const double invRhob = 1.0 / P.rhob;
            P.Vb = P.mb * invRhob;
            P.pOverRho2b = f.p[b] * invRhob * invRhob;
            P.vab = va - f.v[b];
            P.vabVisc = P.vab;
            P.gDotRab = g.dot(P.r);
            visit(P, FromFluid());
        });
        // A wall pushes but never pulls: against walls a negative water pressure counts as
        // zero, so that the free surface does not stick to them (and no tension drags
        // particles into them).
        P.pOverRho2a = std::max(0.0, P.pOverRho2a);
        afterFluid();
        sys.wallCells.forEachCandidate(xa, [&](int b) {
            P.r = xa - w.x[b];
            P.r2 = P.r.squaredNorm();
            if (P.r2 >= support2) return;
            alone = false;
            P.gradW = kernel.F(std::sqrt(P.r2)) * P.r;
            P.mb = w.mass[b];
            P.rhob = w.rho[b];
            const double invRhob = 1.0 / P.rhob;
            P.Vb = P.mb * invRhob;
            P.pOverRho2b = w.p[b] * invRhob * invRhob;
            P.vab = va - w.v[b];
            P.vabVisc = va - w.vNoSlip[b];
            visit(P, FromWall());
        });
        return !alone;
    }

    // Water moving away from a wall relaxes towards the rest density but not beyond it
    // (continuity alone took a splash particle leaving the dam break's lid to 0.59 rho0, a
    // tension of -0.97 B; see Droplets.H).
    static double wallLimited(double drhodt, double drhodtFluid, double rhoa, double rho0)
    {
        return drhodt < drhodtFluid && rhoa <= rho0 ? drhodtFluid : drhodt;
    }

    void operator()(System<D>& sys) const
    {
        auto& f = sys.fluid;
        const Vec<D> g = sys.g;
        const double rho0 = sys.constants.eos.rho0;
        const auto& order = sys.fluidCells.order();
        const long n = long(order.size());
        const Continuity continuity;
        const PressureGradient pressure;
        const bool keepParts = f.use().lagged; // the Verlet update treats them apart

#pragma omp parallel for schedule(static)
        for (long k = 0; k < n; ++k)
        {
            const int a = order[k];
            if (f.kind[a] != Kind::fluid) continue;
            Rates<D> R;
            double drhodtFluid = 0.0;
            const bool seen = visitPairs(
                sys, a,
                [&](const Pair<D>& P, auto neighbour) {
                    continuity.add(P, R);
                    if constexpr (!decltype(neighbour)::value) diffusion.add(P, R);
                    pressure.add(P, R);
                    laminar.add(P, R);
                    artificial.add(P, R);
                },
                [&] { drhodtFluid = R.drhodt + R.diffusion; });
            const double drhodt = wallLimited(R.drhodt + R.diffusion, drhodtFluid, f.rho[a], rho0);
            f.drhodt[a] = float(drhodt);
            if (keepParts)
            {
                f.drhodtWall[a] = float(drhodt - drhodtFluid);
                f.drhodtDiffusion[a] = float(R.diffusion);
            }
            f.dvdt[a] = (R.dvdt + g).template cast<float>();
            f.isolated[a] = !seen;
        }
    }

    // The rates of particle a, each term summed alone (the same pairs as the pass).
    TermRates<D> explain(const System<D>& sys, int a) const
    {
        TermRates<D> T;
        const Continuity continuity;
        const PressureGradient pressure;
        const auto part = [](const auto& term, const Pair<D>& P) {
            Rates<D> R;
            term.add(P, R);
            return R;
        };
        visitPairs(
            sys, a,
            [&](const Pair<D>& P, auto neighbour) {
                constexpr bool wall = decltype(neighbour)::value;
                (wall ? T.wallContinuity : T.continuity) += part(continuity, P).drhodt;
                if constexpr (!wall) T.diffusion += part(diffusion, P).diffusion;
                (wall ? T.wallPressure : T.pressure) += part(pressure, P).dvdt;
                T.laminar += part(laminar, P).dvdt;
                T.artificial += part(artificial, P).dvdt;
            },
            [] {});
        const double fluid = T.continuity + T.diffusion, all = fluid + T.wallContinuity;
        T.wallLimit = wallLimited(all, fluid, sys.fluid.rho[a], sys.constants.eos.rho0) - all;
        T.gravity = sys.g;
        return T;
    }
};

} // namespace seep
