/*---------------------------------------------------------------------------*\
Description
    Pressure term of the momentum equation, paper eq. (15) first sum, with water and wall
    neighbours:

        dv_a/dt -= m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab

    Against walls p_a counts as at least zero (rates/NeighbourSets.H): a wall pushes, never pulls.

    PorePressureGradient, for water that fills the soil's pores (soil/SoilCoupling.H; the pair's
    rho the partial densities phi_w rho_w, v the pore velocity, dv/dt = -grad p / rho_w):

        dv_a/dt -= phi_a m_b (p_a + p_b) / (rho_a rho_b) grad_a W_ab

    sum_b V_b (p_a + p_b) grad W is grad p wherever the volumes V_b = m_b/rho_b fill the kernel,
    however the partial density varies among them (Colagrossi and Landrini 2003, for densities
    that jump); the form above would carry a term p grad(rho)/rho^2 whose discrete error is large
    where the partial density halves across a soil's face.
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

struct PorePressureGradient
{
    static constexpr const char* name = "pressure gradient";
    static constexpr RateSlot slot = RateSlot::acceleration;
    static constexpr unsigned actsOn = water | walls;
    static constexpr bool splitBySet = true;
    static constexpr const char* keyword = nullptr;

    static PorePressureGradient make(const TermContext&) { return {}; }
    static constexpr bool active() { return true; }

    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        const double pa = P.pOverRho2a * P.rhoa * P.rhoa, pb = P.pOverRho2b * P.rhob * P.rhob;
        R.dvdt -= (P.phia * P.Vb * (pa + pb) * P.invRhoa) * P.gradW;
    }
};

} // namespace seep
