// Continuity, paper eq. (13) first term: d rho_a/dt += m_b (v_a - v_b) . grad_a W_ab
#pragma once

#include "Pair.H"

namespace seep {

struct Continuity
{
    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        R.drhodt += P.mb * P.vab.dot(P.gradW);
    }
};

} // namespace seep
