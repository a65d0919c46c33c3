/*---------------------------------------------------------------------------*\
Description
    Continuity, paper eq. (13) first term, with water and wall neighbours:

        d rho_a/dt += m_b (v_a - v_b) . grad_a W_ab

See also
    terms/DensityDiffusion.H (the second term of eq. 13)
\*---------------------------------------------------------------------------*/
#pragma once

#include "Term.H"

namespace seep {

struct Continuity
{
    static constexpr const char* name = "continuity";
    static constexpr RateSlot slot = RateSlot::densityRate;
    static constexpr unsigned actsOn = water | walls;
    static constexpr bool splitBySet = true;
    static constexpr const char* keyword = nullptr;

    static Continuity make(const TermContext&) { return {}; }
    static constexpr bool active() { return true; }

    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        R.drhodt += P.mb * P.vab.dot(P.gradW);
    }
};

} // namespace seep
