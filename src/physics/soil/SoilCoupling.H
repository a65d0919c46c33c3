/*---------------------------------------------------------------------------*\
Description
    What the fluid needs from the fixed soil (docs/model.md section 2):
      S_a   = sum_j V_j W_aj                       soil Shepard sum (1 inside, 0 outside the soil)
      phi_a = sum_j V_j phi_j W_aj / S_a            porosity, paper eq. (17); 1 where S_a = 0
      and the drag coefficients mu/k and beta interpolated the same way, so that the drag
      acceleration, paper eq. (15) third sum with fixed soil, is  -S_a (mu/(k rho_a) + beta |v_a|) v_a.
    In a uniform soil the interpolated coefficients equal those of eq. (16) at phi_a; where zones
    meet, interpolating the coefficients keeps each zone's own law (the paper is silent there).
\*---------------------------------------------------------------------------*/
#pragma once

#include "System.H"

#include <cmath>
#include <stdexcept>

namespace seep {

template<int D, class Kernel>
void interpolateSoil(System<D>& sys, const Kernel& kernel)
{
    auto& f = sys.fluid;
    const auto& s = sys.soil;
    if (!f.use().soil)
        throw std::logic_error("interpolateSoil: the water's soil arrays are not in use (FluidParticles::use)");
    const double support2 = kernel.support() * kernel.support();
    const long n = long(f.size());

#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (f.kind[i] != Kind::fluid) continue;
        double S = 0.0, sumPhi = 0.0, sumLin = 0.0, sumQuad = 0.0;
        const Vec<D> xi = f.x[i];
        sys.soilCells.forEachCandidate(xi, [&](int j) {
            const double r2 = (xi - s.x[j]).squaredNorm();
            if (r2 >= support2) return;
            const double VW = s.volume[j] * kernel.W(std::sqrt(r2));
            S += VW;
            sumPhi += s.porosity[j] * VW;
            sumLin += s.dragLinear[j] * VW;
            sumQuad += s.dragQuadratic[j] * VW;
        });
        f.soilShepard[i] = S;
        if (S > 0.0)
        {
            f.porosity[i] = sumPhi / S;
            f.dragLinear[i] = sumLin / S;
            f.dragQuadratic[i] = sumQuad / S;
        }
        else
        {
            f.porosity[i] = 1.0;
            f.dragLinear[i] = 0.0;
            f.dragQuadratic[i] = 0.0;
        }
    }
}

// Drag decay rate lambda_a = S_a (mu/(k rho_a) + beta |v_a|): dv_a/dt = ... - lambda_a v_a.
template<int D>
inline double dragRate(const FluidParticles<D>& f, std::size_t i)
{
    return f.soilShepard[i] * (f.dragLinear[i] / f.rho[i] + f.dragQuadratic[i] * f.v[i].norm());
}

template<int D>
void addDrag(System<D>& sys)
{
    auto& f = sys.fluid;
    const long n = long(f.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
        if (f.kind[i] == Kind::fluid)
            f.dvdt[i] =
                (f.dvdt[i].template cast<double>() - dragRate(f, std::size_t(i)) * f.v[i]).template cast<float>();
}

} // namespace seep
