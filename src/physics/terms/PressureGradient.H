// Pressure term of the momentum equation, paper eq. (15) first sum:
//   dv_a/dt -= m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab
#pragma once

#include "Pair.H"

namespace seep {

struct PressureGradient
{
    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        R.dvdt -= P.mb * (P.pOverRho2a + P.pOverRho2b) * P.gradW;
    }
};

} // namespace seep
