/*---------------------------------------------------------------------------*\
Description
    Continuity, paper eq. (13) first term, with water and wall neighbours:

        d rho_a/dt += m_b (v_a - v_b) . grad_a W_ab

    PoreContinuity, for water that fills the soil's pores (soil/SoilCoupling.H; v the pore
    velocity, rho the water's own density, phi_w its water fraction, q = phi_w v the Darcy
    velocity). The water's mass in a volume of mixture is phi_w rho, so

        d rho/dt = -(rho / phi_w) div q,
        d rho_a/dt += (rho_a / phi_a) V_b (q_a - q_b) . grad_a W_ab,   V_b = m_b / (phi_b rho_b)

    (the volumes of mixture; the dummies' those of the water they mirror). The same as
    -rho (div v + v . grad phi_w / phi_w), but discretised where the field is smooth: water
    entering a soil's face speeds up to the pore velocity, so div v is large there while div q
    is not. A wetting front entering dry soil sees its neighbours on one side only, where a sum
    gives about half the divergence; on div v that deficit raised its pressure by tens of kPa
    and blew the front apart into a rain of particles (docs/model.md section 1), on div q it is
    a deficit of almost nothing.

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

struct PoreContinuity
{
    static constexpr const char* name = "continuity";
    static constexpr RateSlot slot = RateSlot::densityRate;
    static constexpr unsigned actsOn = water | walls;
    static constexpr bool splitBySet = true;
    static constexpr const char* keyword = nullptr;

    static PoreContinuity make(const TermContext&) { return {}; }
    static constexpr bool active() { return true; }

    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        // P.rhoa = phi_a rho_a: rho_a / phi_a = P.rhoa / phi_a^2
        R.drhodt += P.rhoa / (P.phia * P.phia) * P.Vb * P.qab.dot(P.gradW);
    }
};

} // namespace seep
