// Viscous terms of the momentum equation.
#pragma once

#include "Pair.H"

namespace seep {

struct NoLaminarViscosity
{
    static constexpr bool active = false;
    template<int D>
    void add(const Pair<D>&, Rates<D>&) const {}
};

// Laminar viscosity, paper eq. (15) second sum (Morris et al. 1997, Lo and Shao 2002):
//   dv_a/dt += 2 m_b mu (r_ab . grad_a W_ab) / (rho_a rho_b (|r_ab|^2 + 0.01 h^2)) v_ab
struct LaminarViscosity
{
    static constexpr bool active = true;
    double mu;
    double eta2; // 0.01 h^2

    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        const double f = 2.0 * P.Vb * P.invRhoa * mu * P.r.dot(P.gradW) / (P.r2 + eta2);
        R.dvdt += f * P.vabVisc;
    }
};

struct NoArtificialViscosity
{
    static constexpr bool active = false;
    template<int D>
    void add(const Pair<D>&, Rates<D>&) const {}
};

// Monaghan (1992) artificial viscosity, for approaching pairs only:
//   Pi_ab = -alpha c0 mu_ab / rho_mean,  mu_ab = h v_ab . r_ab / (|r_ab|^2 + 0.01 h^2)
//   dv_a/dt -= m_b Pi_ab grad_a W_ab
struct ArtificialViscosity
{
    static constexpr bool active = true;
    double alphaC0H; // alpha * c0 * h
    double eta2;

    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        const double vr = P.vab.dot(P.r);
        if (vr >= 0.0) return;
        const double pi = -alphaC0H * vr / ((P.r2 + eta2) * 0.5 * (P.rhoa + P.rhob));
        R.dvdt -= P.mb * pi * P.gradW;
    }
};

} // namespace seep
