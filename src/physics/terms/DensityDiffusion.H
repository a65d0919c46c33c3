/*---------------------------------------------------------------------------*\
Description
    delta-SPH density diffusion, paper eq. (13) second term and eq. (14), between water
    particles only (not with walls, as in Molteni and Colagrossi 2009):

        d rho_a/dt += delta h c0 (m_b/rho_b) psi_ab . grad_a W_ab,
        psi_ab = 2 (rho_a - rho_b - rho^H_ab) r_ab / |r_ab|^2

    MolteniColagrossi: rho^H_ab = 0. Fourtakas et al. (2019) subtract the hydrostatic part of the
    density difference, so that water at rest sees no diffusion and does not drift:

        rho^H_ab = rho0 ((1 + rho0 g.(x_a - x_b)/B)^(1/gamma) - 1) = rho0 g.(x_a - x_b) / c0^2 + O(eps^2)

    with eps = rho0 |g| 2h / B < 1e-3 for any sensible c0, so the linear form is used (no pow per
    pair). In soil the water at a steady state is not at rest: its pressure gradient balances
    gravity and the drag, grad p = rho (g - Lambda v), and that is the part subtracted here,

        rho^H_ab = rho0 (g - ((Lambda v)_a + (Lambda v)_b) / 2).(x_a - x_b) / c0^2

    (FluidParticles::drag; the same as Fourtakas' in free water). With the hydrostatic part alone,
    the seepage's own density gradient is diffused wherever it changes: across a soil's face, where
    it jumps by rho0 g i / c0^2, the diffusion takes delta h g / (c0 K) of its density from every
    particle that enters the soil (3.7 % on the Darcy dam at dp = 0.5 m), the particles then pack
    closer than their volumes say, and the pressure term turns that into a head lost at the face in
    proportion to the pressure (0.3-0.4 m at the dam's base: docs/accuracy.md, "The pressure bias").
    The two forms differ only in the coefficient rho0/c0^2 of the subtracted part (zero for
    MolteniColagrossi). Kept apart from continuity in Rates::diffusion: the Verlet update lags it
    (timeIntegration/VerletIntegrator.H).

    Pore water (soil/SoilCoupling.H; the pair's rho the partial densities phi_w rho_w): the
    differences are of the water's own density rho_w, which is hydrostatic across a soil's face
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
    double deltaHC0 = 0.0;    // delta h c0
    double rho0OverC02 = 0.0; // rho0 / c0^2 (Fourtakas), 0 (MolteniColagrossi)
    Vec<3> g = Vec<3>::Zero();

    static DensityDiffusion make(const TermContext& c)
    {
        const auto type = c.schemes.diffusion;
        return {type != DiffusionType::none, c.schemes.delta * c.h * c.eos.c0,
                type == DiffusionType::fourtakas ? c.eos.rho0 / (c.eos.c0 * c.eos.c0) : 0.0, c.g};
    }
    bool active() const { return on; }

    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        // rho0 (g - ((Lambda v)_a + (Lambda v)_b) / 2).(x_a - x_b) / c0^2
        const double rhoH = rho0OverC02 * (g.template head<D>().dot(P.r) - P.dragDotR);
        const double psi = 2.0 * (P.rhoa / P.phia - P.rhob / P.phib - rhoH) / P.r2;
        R.diffusion += deltaHC0 * P.hRatio * P.Vb * psi * P.r.dot(P.gradW);
    }
};

} // namespace seep
