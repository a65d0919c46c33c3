// delta-SPH density diffusion, paper eq. (13) second term and eq. (14):
//   d rho_a/dt += delta h c0 (m_b/rho_b) psi_ab . grad_a W_ab,  psi_ab = 2 (rho_a - rho_b) r_ab/|r_ab|^2
// Applied between fluid particles only (not with walls), as in Molteni and Colagrossi (2009).
#pragma once

#include "Pair.H"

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
        R.diffusion += deltaHC0 * P.Vb * psi * P.r.dot(P.gradW);
    }
};

// Fourtakas et al. (2019): subtract the hydrostatic part of the density difference,
//   rho^H_ab = rho0 ((1 + rho0 g.(x_a - x_b)/B)^(1/gamma) - 1) = rho0 g.(x_a - x_b) / c0^2 + O(eps^2),
// eps = rho0 |g| 2h / B < 1e-3 for any sensible c0, so the linear form is used (no pow per pair),
// so that water at rest sees no diffusion and does not drift (Molteni-Colagrossi does).
struct Fourtakas
{
    static constexpr bool active = true;
    double deltaHC0;
    double rho0OverC02; // rho0 / c0^2

    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        const double rhoH = rho0OverC02 * P.gDotRab;
        const double psi = 2.0 * (P.rhoa - P.rhob - rhoH) / P.r2;
        R.diffusion += deltaHC0 * P.Vb * psi * P.r.dot(P.gradW);
    }
};

} // namespace seep
