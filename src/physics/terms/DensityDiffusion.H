// delta-SPH density diffusion, paper eq. (13) second term and eq. (14):
//   d rho_a/dt += delta h c0 (m_b/rho_b) psi_ab . grad_a W_ab,  psi_ab = 2 (rho_a - rho_b) r_ab/|r_ab|^2
// Applied between fluid particles only (not with walls), as in Molteni and Colagrossi (2009).
#pragma once

#include "Pair.H"

#include <cmath>

namespace seep {

struct NoDensityDiffusion
{
    static constexpr bool active = false;
    template<int D>
    void add(const Pair<D>&, Rates<D>&) const {}
};

struct MolteniColagrossi
{
    static constexpr bool active = true;
    double deltaHC0; // delta * h * c0

    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        const double psi = 2.0 * (P.rhoa - P.rhob) / P.r2;
        R.drhodt += deltaHC0 * (P.mb / P.rhob) * psi * P.r.dot(P.gradW);
    }
};

// Fourtakas et al. (2019): subtract the hydrostatic part of the density difference,
//   rho^H_ab = rho0 ((1 + rho0 g.(x_a - x_b)/B)^(1/gamma) - 1),
// so that water at rest sees no diffusion and does not drift (Molteni-Colagrossi does).
struct Fourtakas
{
    static constexpr bool active = true;
    double deltaHC0;
    double rho0;
    double rho0OverB; // rho0 / B
    double invGamma;

    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        const double rhoH = rho0 * (std::pow(1.0 + rho0OverB * P.gDotRab, invGamma) - 1.0);
        const double psi = 2.0 * (P.rhoa - P.rhob - rhoH) / P.r2;
        R.drhodt += deltaHC0 * (P.mb / P.rhob) * psi * P.r.dot(P.gradW);
    }
};

} // namespace seep
