/*---------------------------------------------------------------------------*\
Description
    Laminar viscosity, paper eq. (15) second sum (Morris et al. 1997, Lo and Shao 2002), with
    water and wall neighbours (the walls show their no-slip velocity, walls/WallPressure.H):

        dv_a/dt += 2 m_b mu (r_ab . grad_a W_ab) / (rho_a rho_b (|r_ab|^2 + 0.01 h^2)) v_ab

Usage
    system/sphSchemes:
        viscosity { laminar yes; }
\*---------------------------------------------------------------------------*/
#pragma once

#include "Term.H"

namespace seep {

struct LaminarViscosity
{
    static constexpr const char* name = "laminar viscosity";
    static constexpr RateSlot slot = RateSlot::acceleration;
    static constexpr unsigned actsOn = water | walls;
    static constexpr bool splitBySet = false;
    static constexpr const char* keyword = "viscosity";

    bool on = false;
    double mu = 0.0;
    double eta2 = 0.0; // 0.01 h^2

    static LaminarViscosity make(const TermContext& c) { return {c.schemes.laminarViscosity, c.mu, 0.01 * c.h * c.h}; }
    bool active() const { return on; }

    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        const double f = 2.0 * P.Vb * P.invRhoa * mu * P.r.dot(P.gradW) / (P.r2 + eta2);
        R.dvdt += f * P.vabVisc;
    }
};

} // namespace seep
