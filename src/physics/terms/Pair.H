// What a pair term sees of particle a (the one being updated) and its neighbour b.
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
    double pOverRho2a, pOverRho2b; // p / rho^2 of a and b
    double invRhoa;                // 1 / rho_a
    Vec<D> vab;     // v_a - v_b with b's own velocity (continuity, artificial viscosity)
    Vec<D> vabVisc; // v_a - v_b with the velocity b shows the viscous term (walls: no-slip)
    double gDotRab; // g . (x_a - x_b), for the hydrostatic density difference
};

// What the pair terms add up for particle a.
template<int D>
struct Rates
{
    double drhodt = 0.0;
    double diffusion = 0.0; // the density diffusion's part of d rho/dt, kept apart (VerletIntegrator.H)
    Vec<D> dvdt = Vec<D>::Zero();
};

} // namespace seep
