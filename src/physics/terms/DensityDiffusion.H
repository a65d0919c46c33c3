/*---------------------------------------------------------------------------*\
Description
    delta-SPH density diffusion, paper eq. (13) second term and eq. (14), between water
    particles only (not with walls, as in Molteni and Colagrossi 2009):

        d rho_a/dt += delta h c0 (m_b/rho_b) psi_ab . grad_a W_ab,
        psi_ab = 2 (rho_a - rho_b - rho^H_ab) r_ab / |r_ab|^2

    MolteniColagrossi: rho^H_ab = 0. Fourtakas et al. (2019) subtract the hydrostatic part of the
    density difference, so that water at rest sees no diffusion and does not drift. In soil the
    water at a steady state is not at rest: its pressure gradient balances gravity and the drag,
    grad p = rho (g - Lambda v), and that is the part subtracted here.

    The density difference is taken through the specific enthalpy e = c^2 / (gamma - 1)
    (EquationOfState.H), whose gradient is grad p / rho, g - Lambda v in steady seepage and g at
    rest, exactly (the density's is (rho/c^2) g, which changes with depth):

        rho_a - rho_b - rho^H_ab  ->  (rho0/c0^2) (e_a - e_b - (g - ((Lambda v)_a + (Lambda v)_b) / 2).r_ab)

    (FluidParticles::drag; MolteniColagrossi: (rho0/c0^2) (e_a - e_b)). The two agree to first order
    (rho0/c0^2 de = x^5 drho, x = rho/rho0: the diffusion is 5 % stronger at 10 m depth with
    c0 = 100 m/s); the difference is what is subtracted. Fourtakas write rho0 g.r / c0^2, the
    density gradient at rho0, which at depth exceeds the actual one (5 % at 10 m), so water at
    rest was not quite at rest for the diffusion: where its kernel is cut (at a wall, at the
    surface) the excess is not summed away, and the tank held 60 s (dp 0.1 m, c0 = 40 m/s) read
    +1.6 % at its base, its level up 1.4 mm (+0.5 % and 0.4 mm now: docs/accuracy.md, "The
    diffusion made exact at rest"). With
    the enthalpy the subtraction is exact at rest for any depth and c0, and water's e costs a few
    flops a pair, from p and 1/rho, which the pair has (EquationOfState::EnthalpyOfState; a
    logarithm for the isothermal gamma = 1; a coefficient at the pair's mean density, the other
    way to it, cost 4 % of a step).

    With the hydrostatic part alone subtracted (Fourtakas' form, the drag left out), the seepage's
    own density gradient is diffused wherever it changes: across a soil's face, where it jumps by
    rho0 g i / c0^2, the diffusion takes delta h g / (c0 K) of its density from every particle that
    enters the soil (3.7 % on the Darcy dam at dp = 0.5 m), the particles then pack closer than
    their volumes say, and the pressure term turns that into a head lost at the face in proportion
    to the pressure (0.3-0.4 m at the dam's base: docs/accuracy.md, "The pressure bias"). Kept apart
    from continuity in Rates::diffusion: the Verlet update lags it (timeIntegration/VerletIntegrator.H).

    The walls: summed over the walls' dummies too, the diffusion read the same on the dams and in
    the tank (docs/accuracy.md) and stops conserving the water's density (a pair with a dummy
    changes a's density alone); over the water only psi_ab = -psi_ba moves density, it makes none.

    Pore water (soil/SoilCoupling.H; the pair's rho the partial densities phi_w rho_w): the
    enthalpies are of the water's own density rho_w, which is hydrostatic across a soil's face
    where the partial density jumps; V_b is b's volume of mixture and h the pair's.

Usage
    system/sphSchemes:
        densityDiffusion { type Fourtakas; delta 0.05; }   // or MolteniColagrossi, none
\*---------------------------------------------------------------------------*/
#pragma once

#include "Term.H"

namespace seep {

struct DensityDiffusion
{
    static constexpr const char* name = "density diffusion";
    static constexpr RateSlot slot = RateSlot::diffusionRate;
    static constexpr unsigned actsOn = water;
    static constexpr bool splitBySet = false;
    static constexpr const char* keyword = "densityDiffusion";

    bool on = false;
    double coefficient = 0.0; // 2 delta h c0 rho0 / c0^2
    double subtracted = 0.0;  // 1: Fourtakas' (with the drag), 0: MolteniColagrossi
    Vec<3> g = Vec<3>::Zero();

    static DensityDiffusion make(const TermContext& c)
    {
        const auto type = c.schemes.diffusion;
        return {type != DiffusionType::none, 2.0 * c.schemes.delta * c.h * c.eos.rho0 / c.eos.c0,
                type == DiffusionType::fourtakas ? 1.0 : 0.0, c.g};
    }
    bool active() const { return on; }

    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        // e_a - e_b - (g - ((Lambda v)_a + (Lambda v)_b) / 2).(x_a - x_b)
        const double de = P.ea - P.eb - subtracted * (g.template head<D>().dot(P.r) - P.dragDotR);
        R.diffusion += coefficient * P.hRatio * P.Vb * de / P.r2 * P.r.dot(P.gradW);
    }
};

} // namespace seep
