/*---------------------------------------------------------------------------*\
Description
    Pressure term of the momentum equation, paper eq. (15) first sum, with water and wall
    neighbours:

        dv_a/dt -= m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab

    Against walls p_a counts as at least zero (rates/NeighbourSets.H): a wall pushes, never pulls.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Term.H"

namespace seep {

struct PressureGradient
{
    static constexpr const char* name = "pressure gradient";
    static constexpr RateSlot slot = RateSlot::acceleration;
    static constexpr unsigned actsOn = water | walls;
    static constexpr bool splitBySet = true;
    static constexpr const char* keyword = nullptr;

    static PressureGradient make(const TermContext&) { return {}; }
    static constexpr bool active() { return true; }

    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        R.dvdt -= P.mb * (P.pOverRho2a + P.pOverRho2b) * P.gradW;
    }
};

} // namespace seep
