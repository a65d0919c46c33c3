/*---------------------------------------------------------------------------*\
Description
    SPH interpolation of the water's fields at an arbitrary point, Shepard-normalised, over fluid
    (and buffer) particles together with the dummy wall particles, so that a point at a wall still
    reads the wall's extrapolated pressure. Volumes are m/rho (pore water's: its volume of mixture,
    m/(phi_w rho), each water particle's kernel at its own smoothing length: SoilCoupling.H). A
    point sees what a particle there would see: nothing through a thin wall, the thin walls'
    dummies of its side (walls/ThinWalls.H).
\*---------------------------------------------------------------------------*/
#pragma once

#include "RateEvaluator.H"
#include "System.H"

#include <cmath>

namespace seep {

template<int D>
struct PointSample
{
    double fluidShepard = 0.0; // sum_b V_b W over water particles: 1 inside the water, 0 in air
    double wallShepard = 0.0;
    double p = 0.0;
    Vec<D> U = Vec<D>::Zero();
    // Wet when the water fills at least half of the kernel volume that the wall leaves free
    // (the same 0.5 criterion as the free-surface line).
    bool wet() const { return fluidShepard >= 0.5 * (1.0 - std::min(1.0, wallShepard)); }
};

// V_j W(x - x_j) of water particle j at x, 0 beyond its support (pore water: at its own h).
template<int D>
double waterWeight(const System<D>& sys, const RateEvaluator<D>& k, std::size_t j, double r2)
{
    const auto& f = sys.fluid;
    const bool pore = sys.poreWater();
    const double reach = pore ? k.support() * f.h[j] / sys.h : k.support();
    if (r2 >= reach * reach) return 0.0;
    return f.mixtureVolume(j) * (pore ? k.W(std::sqrt(r2), f.h[j]) : k.W(std::sqrt(r2)));
}

template<int D>
double fluidShepard(const System<D>& sys, const RateEvaluator<D>& k, const Vec<D>& x)
{
    const auto& f = sys.fluid;
    const bool near = !sys.thinWalls.empty() && sys.thinWalls.near(x);
    double s = 0.0;
    sys.fluidCells.forEachCandidate(x, [&](int j) {
        if (near && sys.thinWalls.blocks(x, f.x[j])) return;
        s += waterWeight(sys, k, std::size_t(j), (x - f.x[j]).squaredNorm());
    });
    return s;
}

template<int D>
PointSample<D> samplePoint(const System<D>& sys, const RateEvaluator<D>& k, const Vec<D>& x)
{
    const double support2 = k.support() * k.support();
    PointSample<D> out;
    double sumP = 0.0;
    Vec<D> sumU = Vec<D>::Zero();
    const auto& f = sys.fluid;
    const ThinWalls<D>& t = sys.thinWalls;
    const bool near = !t.empty() && t.near(x);
    sys.fluidCells.forEachCandidate(x, [&](int j) {
        if (near && t.blocks(x, f.x[j])) return;
        const double VW = waterWeight(sys, k, std::size_t(j), (x - f.x[j]).squaredNorm());
        if (VW == 0.0) return;
        out.fluidShepard += VW;
        sumP += f.p[j] * VW;
        sumU += f.v[j] * VW;
    });
    const auto addWall = [&](const WallParticles<D>& w, int j, bool seen) {
        const double r2 = (x - w.x[j]).squaredNorm();
        if (r2 >= support2 || !seen) return;
        const double VW = w.mass[j] / w.rho[j] * k.W(std::sqrt(r2));
        out.wallShepard += VW;
        sumP += w.p[j] * VW;
        sumU += w.v[j] * VW;
    };
    sys.wallCells.forEachCandidate(
        x, [&](int j) { addWall(sys.wall, j, !(near && t.blocks(x, sys.wall.x[std::size_t(j)]))); });

    const double total = out.fluidShepard + out.wallShepard;
    if (out.wet() && total > 0.0)
    {
        out.p = sumP / total;
        out.U = sumU / total;
    }
    return out;
}

} // namespace seep
