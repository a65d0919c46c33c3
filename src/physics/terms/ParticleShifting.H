/*---------------------------------------------------------------------------*\
Description
    Particle shifting (Lind et al. 2012; the rate of Xu et al. 2009): each step every water
    particle moves a little down the gradient of the water's concentration, at the rate its own
    motion disorders the particles, so that the disorder, and the pressure noise and the short
    pressure gradient that come with it (docs/accuracy.md, "Particle shifting"), do not build up:

        dr_a = -A h |v_a| dt grad C_a,   grad C_a = sum_b V_b grad_a W_ab   (water and walls)

    A the coefficient: a diffusion of the positions with coefficient A h |v|; water at rest does
    not shift. (Sun et al. 2017 shift at the fastest water's speed everywhere; on the dams that
    raised the soil's heads and their noise: docs/accuracy.md.) The pair term gathers grad C,
    the density's gradient and the kernel's first moment B = -sum_b V_b grad_a W_ab r_ab^T (the
    identity in a full kernel; its trace, the position divergence, D there and about D/2 at a
    free surface). Before each step shiftParticles:
     - leaves in place the particles of a free surface (trace B below `surface` D), where the
       concentration falls because the water ends, not because it is disordered;
     - shifts the particles within their reach only along the surface (the normal the surface
       particles' concentration gradients give there);
     - limits a shift to `maxShift` h, and drops one that would end in a wall or cross a
       sheet pile;
     - moves each particle's density with it to first order, rho += dr . B^-1 sum_b V_b
       (rho_b - rho_a) grad_a W_ab (both of the Verlet scheme's levels), so that a hydrostatic
       state stays hydrostatic.
    Not with pore water (one smoothing length assumed); with the kernel WendlandC6 only (the
    other kernels' passes are compiled without the term: RateEvaluator.H).

Usage
    system/sphSchemes (off without the entry):
        particleShifting
        {
            coefficient 1;      // A (default 1)
            surface     0.75;   // trace B / D below which a particle is at a free surface
            maxShift    0.05;   // the largest shift of a step, in h
        }
\*---------------------------------------------------------------------------*/
#pragma once

#include "System.H"
#include "Term.H"
#include "WallContact.H"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <vector>

namespace seep {

struct ParticleShifting
{
    static constexpr const char* name = "particle shifting";
    static constexpr RateSlot slot = RateSlot::shifting;
    static constexpr unsigned actsOn = water | walls;
    static constexpr bool splitBySet = false;
    static constexpr const char* keyword = nullptr; // read by readSchemes (SchemeSettings::shifting)

    bool on = false;

    static ParticleShifting make(const TermContext& c) { return {c.schemes.shifting.coefficient > 0.0}; }
    bool active() const { return on; }

    template<int D>
    void add(const Pair<D>& P, Rates<D>& R) const
    {
        R.gradC += P.Vb * P.gradW;
        R.gradRho += (P.Vb * (P.rhob - P.rhoa)) * P.gradW;
        R.B.noalias() -= (P.Vb * P.gradW) * P.r.transpose();
    }
};

// Moves the water particles by their shifts for a step of dt, from the sums of the evaluation
// just made (its cell list, and which water is within reach of a sheet pile, still those of the
// particles' positions); `support` the kernel's.
template<int D>
void shiftParticles(System<D>& sys, const ShiftingSettings& s, double dt, double support)
{
    auto& f = sys.fluid;
    if (f.shiftGradC.empty() || !(s.coefficient > 0.0)) return;
    const double scale = s.coefficient * sys.h * dt, cap = s.maxShift * sys.h, surface = s.surface * D;
    const long n = long(f.size());
    // the free surface's particles, and the normal each water particle within their reach sees:
    // the sum of their concentration gradients, each weighted by its distance (a scatter from the
    // few surface particles, serial)
    std::vector<Vec<D>> normal(f.size(), Vec<D>::Zero());
    std::vector<char> band(f.size(), 0);
    const double support2 = support * support;
    for (long i = 0; i < n; ++i)
    {
        if (f.kind[i] != Kind::fluid || !(f.shiftDivR[i] < surface)) continue;
        const Vec<D> gi = f.shiftGradC[i].template cast<double>();
        const Vec<D> xi = f.x[i];
        band[i] = 2;
        // a pair crosses a pile only within the kernel's reach of it (fluidNear, as the pass)
        const bool nearPile = !sys.thinWalls.empty() && sys.thinWalls.fluidNear[std::size_t(i)];
        sys.fluidCells.forEachCandidate(xi, [&](int b) {
            const double r2 = (f.x[b] - xi).squaredNorm();
            if (r2 >= support2) return;
            if (nearPile && sys.thinWalls.blocks(xi, f.x[b])) return; // behind a sheet pile
            if (band[b] == 0) band[b] = 1;
            normal[b] += (1.0 - std::sqrt(r2 / support2)) * gi;
        });
    }
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (f.kind[i] != Kind::fluid || band[i] == 2) continue; // at a free surface: stays
        Vec<D> dr = -(scale * f.v[i].norm()) * f.shiftGradC[i].template cast<double>();
        if (band[i] == 1)
        {
            // within reach of the surface: only along it (its concentration gradient is mostly
            // the water's end there, not its disorder)
            const double n2 = normal[i].squaredNorm();
            if (n2 > 0.0) dr -= (dr.dot(normal[i]) / n2) * normal[i];
        }
        const double len = dr.norm();
        if (len > cap) dr *= cap / len;
        // never into a wall: the walls' checks (WallContact.H, ThinWalls.H) look at the step's
        // move from x0, which is set after the shift
        const Vec<D> to = f.x[i] + dr;
        if (wallCellHolding(sys, to) >= 0 ||
            (!sys.thinWalls.empty() && sys.thinWalls.fluidNear[std::size_t(i)] && sys.thinWalls.blocks(f.x[i], to)))
            continue;
        f.x[i] = to;
        // the density where the particle now is (to first order), at both of Verlet's levels
        const double drho = dr.dot(f.shiftGradRho[i].template cast<double>());
        f.rho[i] += drho;
        if (!f.rho0.empty()) f.rho0[i] += drho;
    }
}

} // namespace seep
