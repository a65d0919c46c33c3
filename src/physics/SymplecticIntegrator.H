// Symplectic position-Verlet scheme (Leimkuhler et al. 1996; as in DualSPHysics), second order,
// two rate evaluations per step:
//   predictor: x* = x + dt/2 v, v* = v + dt/2 a(n), rho* = rho + dt/2 drho(n)
//   corrector: v' = v + dt a(*), x' = x + dt (v + v')/2,
//              rho' = rho (2 - eps)/(2 + eps), eps = -drho(*)/rho* dt
// Buffer particles are not integrated: they move with their imposed velocity.
#pragma once

#include "System.H"

namespace seep {

template<int D>
struct SymplecticIntegrator
{
    static void predict(System<D>& sys, double dt)
    {
        auto& f = sys.fluid;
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
            f.v[i] += half * f.dvdt[i];
            f.rho[i] += half * f.drhodt[i];
        }
    }

    static void correct(System<D>& sys, double dt)
    {
        auto& f = sys.fluid;
        const long n = long(f.size());
#pragma omp parallel for schedule(static)
        for (long i = 0; i < n; ++i)
        {
            if (f.kind[i] != Kind::fluid)
            {
                f.x[i] = f.x0[i] + dt * f.v[i];
                continue;
            }
            const double eps = -f.drhodt[i] / f.rho[i] * dt;
            f.v[i] = f.v0[i] + dt * f.dvdt[i];
            f.x[i] = f.x0[i] + 0.5 * dt * (f.v0[i] + f.v[i]);
            f.rho[i] = f.rho0[i] * (2.0 - eps) / (2.0 + eps);
        }
    }
};

} // namespace seep
