/*---------------------------------------------------------------------------*\
Description
    Monaghan (1992) artificial viscosity, for approaching pairs only, with water and wall
    neighbours:

        Pi_ab = -alpha c0 mu_ab / rho_mean,  mu_ab = h v_ab . r_ab / (|r_ab|^2 + 0.01 h^2)
        dv_a/dt -= m_b Pi_ab grad_a W_ab

Usage
    system/sphSchemes:
        viscosity { artificial 0.01; }   // alpha; 0 (the default) switches it off
\*---------------------------------------------------------------------------*/
#pragma once

#include "Term.H"

namespace seep {

struct ArtificialViscosity
{
    static constexpr const char* name = "artificial viscosity";
    static constexpr RateSlot slot = RateSlot::acceleration;
    static constexpr unsigned actsOn = water | walls;
    static constexpr bool splitBySet = false;
    static constexpr const char* keyword = "viscosity";

    double alphaC0H = 0.0; // alpha c0 h
    double eta2 = 0.0;     // 0.01 h^2

    static ArtificialViscosity make(const TermContext& c)
    {
        return {c.schemes.artificialAlpha * c.eos.c0 * c.h, 0.01 * c.h * c.h};
    }
    bool active() const { return alphaC0H > 0.0; }

    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        const double vr = P.vab.dot(P.r);
        if (vr >= 0.0) return;
        const double pi = -alphaC0H * P.hRatio * vr / ((P.r2 + eta2 * P.hRatio * P.hRatio) * 0.5 * (P.rhoa + P.rhob));
        R.dvdt -= P.mb * pi * P.gradW;
    }
};

} // namespace seep
