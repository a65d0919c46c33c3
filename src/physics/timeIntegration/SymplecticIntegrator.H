/*---------------------------------------------------------------------------*\
Description
    Symplectic position-Verlet scheme (Leimkuhler et al. 1996; as in DualSPHysics), second order,
    two rate evaluations per step:
      predictor: x* = x + dt/2 v, v* = v + dt/2 a(n), rho* = rho + dt/2 drho(n)
      corrector: v' = v + dt a(*), x' = x + dt (v + v')/2,
                 rho' = rho (2 - eps)/(2 + eps), eps = -drho(*)/rho* dt
    Buffer particles are not integrated: they move with their imposed velocity.
    With the drag integrated exactly (exactDrag; a(n) then leaves the drag out), each velocity
    update solves dv/dt = a - lambda v over its interval tau with a and the drag decay rate lambda
    (SoilCoupling.H: dragRate, taken at the state the rates were evaluated at) held fixed:
      v(tau) = v e^(-lambda tau) + a (1 - e^(-lambda tau)) / lambda,
    stable for any lambda tau, the same steady balance a = lambda v as the explicit drag, and the
    explicit update where lambda tau is small.
\*---------------------------------------------------------------------------*/
#pragma once

#include "SoilCoupling.H"
#include "System.H"

#include <cmath>

namespace seep {

template<int D>
inline Vec<D> decayingVelocity(const Vec<D>& v, const Vec<D>& a, double lambda, double tau)
{
    const double x = lambda * tau;
    if (x < 1e-12) return v + tau * a;
    return std::exp(-x) * v + (-std::expm1(-x) / lambda) * a;
}

template<int D>
struct SymplecticIntegrator
{
    static void predict(System<D>& sys, double dt, bool exactDrag)
    {
        auto& f = sys.fluid;
        exactDrag = exactDrag && f.use().soil; // no soil, no drag
        const long n = long(f.size());
        const double half = 0.5 * dt;
#pragma omp parallel for schedule(static)
        for (long i = 0; i < n; ++i)
        {
            f.x0[i] = f.x[i];
            f.v0[i] = f.v[i];
            f.rho0[i] = f.rho[i];
            f.x[i] += half * f.v[i];
            if (f.kind[i] != Kind::fluid) continue;
            const Vec<D> a = f.dvdt[i].template cast<double>();
            f.v[i] =
                exactDrag ? decayingVelocity(f.v[i], a, dragRate(f, std::size_t(i)), half) : Vec<D>(f.v[i] + half * a);
            f.rho[i] += half * double(f.drhodt[i]);
        }
    }

    static void correct(System<D>& sys, double dt, bool exactDrag)
    {
        auto& f = sys.fluid;
        exactDrag = exactDrag && f.use().soil;
        const long n = long(f.size());
#pragma omp parallel for schedule(static)
        for (long i = 0; i < n; ++i)
        {
            if (f.kind[i] != Kind::fluid)
            {
                f.x[i] = f.x0[i] + dt * f.v[i];
                continue;
            }
            const double eps = -double(f.drhodt[i]) / f.rho[i] * dt;
            const Vec<D> a = f.dvdt[i].template cast<double>();
            f.v[i] =
                exactDrag ? decayingVelocity(f.v0[i], a, dragRate(f, std::size_t(i)), dt) : Vec<D>(f.v0[i] + dt * a);
            f.x[i] = f.x0[i] + 0.5 * dt * (f.v0[i] + f.v[i]);
            f.rho[i] = f.rho0[i] * (2.0 - eps) / (2.0 + eps);
        }
    }
};

} // namespace seep
