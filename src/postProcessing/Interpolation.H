/*---------------------------------------------------------------------------*\
Description
    SPH interpolation of the water's fields at an arbitrary point, Shepard-normalised, over fluid
    (and buffer) particles together with the dummy wall particles, so that a point at a wall still
    reads the wall's extrapolated pressure. Volumes are m/rho.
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

template<int D>
double fluidShepard(const System<D>& sys, const RateEvaluator<D>& k, const Vec<D>& x)
{
    const double support2 = k.support() * k.support();
    const auto& f = sys.fluid;
    double s = 0.0;
    sys.fluidCells.forEachCandidate(x, [&](int j) {
        const double r2 = (x - f.x[j]).squaredNorm();
        if (r2 < support2) s += f.mass[j] / f.rho[j] * k.W(std::sqrt(r2));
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
    sys.fluidCells.forEachCandidate(x, [&](int j) {
        const double r2 = (x - f.x[j]).squaredNorm();
        if (r2 >= support2) return;
        const double VW = f.mass[j] / f.rho[j] * k.W(std::sqrt(r2));
        out.fluidShepard += VW;
        sumP += f.p[j] * VW;
        sumU += f.v[j] * VW;
    });
    const auto& w = sys.wall;
    sys.wallCells.forEachCandidate(x, [&](int j) {
        const double r2 = (x - w.x[j]).squaredNorm();
        if (r2 >= support2) return;
        const double VW = w.mass[j] / w.rho[j] * k.W(std::sqrt(r2));
        out.wallShepard += VW;
        sumP += w.p[j] * VW;
        sumU += w.v[j] * VW;
    });
    const double total = out.fluidShepard + out.wallShepard;
    if (out.wet() && total > 0.0)
    {
        out.p = sumP / total;
        out.U = sumU / total;
    }
    return out;
}

} // namespace seep
