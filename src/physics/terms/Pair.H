/*---------------------------------------------------------------------------*\
Description
    What a pair term sees of particle a (the one being updated) and of one neighbour b, set up
    once per pair by the fused pass (rates/FluidForces.H), and the rates the terms add to.

    Neighbour sets: the water (fluid and buffer particles) and the dummy walls; a pair term
    declares which of them it acts on (Term.H).

See also
    terms/Term.H, rates/NeighbourSets.H
\*---------------------------------------------------------------------------*/
#pragma once

#include "Vector.H"

namespace seep {

template<int D>
struct Pair
{
    Vec<D> r;     // x_a - x_b
    double r2;    // |r|^2
    Vec<D> gradW; // grad_a W_ab
    double mb, rhoa, rhob;
    double Vb;                     // m_b / rho_b
    double pOverRho2a, pOverRho2b; // p / rho^2 of a and b (against walls p_a >= 0: NeighbourSets.H)
    double invRhoa;                // 1 / rho_a
    Vec<D> vab;                    // v_a - v_b with b's own velocity (continuity, artificial viscosity)
    Vec<D> vabVisc;                // v_a - v_b with the velocity b shows the viscous term (walls: no-slip)
    // Pore water (soil/SoilCoupling.H) only, else 1: the pair's smoothing length (the mean of a's
    // and b's) over the case's h, and a's and b's water fractions; rho above is then the water's
    // partial density phi_w rho_w and m_b b's water mass (a wall's: those of the water it
    // mirrors), and qab = phi_a v_a - phi_b v_b the difference of their Darcy velocities
    double hRatio, phia, phib;
    Vec<D> qab;
    // Water pairs only (not set for walls), for the density diffusion: a's and b's specific
    // enthalpy e = c^2 / (gamma - 1) (EquationOfState.H: linear in position at rest; for pore
    // water the water's own), and the pair's mean drag deceleration along r,
    // ((Lambda v)_a + (Lambda v)_b) / 2 . r (FluidParticles::drag; zero without soil)
    double ea, eb;
    double dragDotR;
};

// What the pair terms add up for particle a. Each term adds to one of the three.
template<int D>
struct Rates
{
    double drhodt = 0.0;
    double diffusion = 0.0; // the density diffusion's part of d rho/dt, kept apart (VerletIntegrator.H)
    Vec<D> dvdt = Vec<D>::Zero();
    // the particle shifting's sums (terms/ParticleShifting.H), not rates: the water's concentration
    // gradient sum V_b grad W, sum V_b (rho_b - rho_a) grad W and the kernel's first moment
    // B = -sum V_b grad W r^T (the identity in a full kernel; its trace the position divergence)
    Vec<D> gradC = Vec<D>::Zero();
    Vec<D> gradRho = Vec<D>::Zero();
    Eigen::Matrix<double, D, D> B = Eigen::Matrix<double, D, D>::Zero();
};

} // namespace seep
