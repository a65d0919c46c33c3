// Per-step work of the inlet/outlet buffers (see OpenBoundary.H): impose their state before
// each rate evaluation, and exchange water with them after each step.
#pragma once

#include "System.H"

#include <cmath>

namespace seep {

// Distance in front of the plane at which the water's velocity is sampled for a buffer: of 0,
// h/2, h and 2h, h/2 lost the least head across the buffers of a soil column (at the outlet
// 1.6 % against 3.5 %, 6 % and 12 %; at the inlet 2h lost 10 to 17 % where h/2 lost 0 to 3 %).
inline double samplingDistance(double h) { return 0.5 * h; }

// Shepard-interpolated x-velocity of the water (fluid particles only) at `x`; 0 where there is
// less than a tenth of a kernel of water (no meaningful velocity to take over).
template<int D, class Kernel>
double waterVelocityX(const System<D>& sys, const Kernel& kernel, const Vec<D>& x)
{
    const auto& f = sys.fluid;
    const double support2 = kernel.support() * kernel.support();
    double sumVW = 0.0, sumUW = 0.0;
    sys.fluidCells.forEachCandidate(x, [&](int j) {
        if (f.kind[j] != Kind::fluid) return;
        const double r2 = (x - f.x[j]).squaredNorm();
        if (r2 >= support2) return;
        const double VW = f.mass[j] / f.rho[j] * kernel.W(std::sqrt(r2));
        sumVW += VW;
        sumUW += f.v[j][0] * VW;
    });
    return sumVW > 0.1 ? sumUW / sumVW : 0.0;
}

// Buffer particles: hydrostatic pressure of the level held, and the water's velocity along x in
// front of the plane at the particle's height. Sampling at a fixed distance, not at each
// particle's mirror point, moves every particle of a row alike, so a row stays a regular lattice
// and its refills land exactly one buffer depth behind.
template<int D, class Kernel>
void imposeBufferState(System<D>& sys, const Kernel& kernel)
{
    if (sys.boundaries.empty()) return;
    auto& f = sys.fluid;
    const auto& eos = sys.constants.eos;
    const double gMag = sys.gravity();
    const long n = long(f.size());

#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (f.kind[i] == Kind::fluid) continue;
        for (const OpenBoundary& b : sys.boundaries)
        {
            if (b.kind != f.kind[i] || !b.claims(f.x[i][0])) continue;
            Vec<D> xs = f.x[i];
            xs[0] = b.xAt(samplingDistance(sys.h));
            f.v[i] = Vec<D>::Zero();
            const double u = waterVelocityX(sys, kernel, xs);
            // An inlet's open reservoir only gives water: copying a backward velocity as well let
            // the buffer and the water in front of it retreat together with the free surface, a
            // sloshing mode nothing restores (in the Darcy dam at dp = 0.5 m: discharge -4.5 %,
            // inflow 1.36 against outflow 1.03, 103 particles pushed into the base; with the
            // clamp -1.5 %, 1.00 against 1.00, none). Under a lid (top below the level) there is
            // no free surface to slosh, and the clamp would only rectify the acoustic oscillation
            // of the water column (soil column: -10 % of discharge), so it is not applied there.
            const bool openReservoir = b.kind == Kind::inlet && b.top >= b.level;
            f.v[i][0] = openReservoir ? b.direction * std::max(0.0, b.direction * u) : u;
            f.p[i] = eos.rho0 * gMag * std::max(0.0, b.level - f.x[i][1]);
            f.rho[i] = eos.density(f.p[i]);
            break;
        }
    }
}

// The walls are lattices of dummy particles: the solid is the union of their cells of side dp.
// A water particle inside one has gone through the wall's surface.
template<int D>
bool insideWall(const System<D>& sys, const Vec<D>& x)
{
    bool inside = false;
    const double half = 0.5 * sys.dp * (1.0 - 1e-9);
    sys.wallCells.forEachCandidate(x, [&](int w) {
        if (((x - sys.wall.x[w]).cwiseAbs().array() < half).all()) inside = true;
    });
    return inside;
}

// After a step: the exchanges of OpenBoundary.H, and the removal of water that left the domain
// box or got into a wall (counted: a particle in a wall is a failure of the wall model that the
// log reports).
template<int D>
void exchangeWithBuffers(System<D>& sys)
{
    auto& f = sys.fluid;
    const double rho0 = sys.constants.eos.rho0;
    auto& k = sys.counters;
    // volume counted positive in the flow direction: into the domain at inlets, out at outlets
    auto count = [&](const OpenBoundary& b, double volumeIntoDomain) {
        if (b.kind == Kind::inlet)
            k.volumeIn += volumeIntoDomain;
        else
            k.volumeOut -= volumeIntoDomain;
    };

    const std::size_t n = f.size();
    std::vector<char> remove(n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double volume = f.mass[i] / rho0;
        for (const OpenBoundary& b : sys.boundaries)
        {
            if (!b.claims(f.x[i][0]) || (f.kind[i] != Kind::fluid && f.kind[i] != b.kind)) continue;
            const double d = b.intoDomain(f.x[i][0]);
            if (f.kind[i] == Kind::fluid && d < 0.0)
            {
                count(b, -volume);
                if (b.kind == Kind::inlet) // flowed back into the reservoir
                    remove[i] = 1;
                else // on its way out through the outlet's buffer
                    f.kind[i] = b.kind;
            }
            else if (f.kind[i] == b.kind && d >= 0.0)
            {
                f.kind[i] = Kind::fluid;
                count(b, volume);
                ++k.emitted;
                if (f.x[i][1] < std::min(b.level, b.top))
                {
                    Vec<D> copy = f.x[i];
                    copy[0] = b.xAt(d - b.depth());
                    f.add(copy, f.v[i], f.rho[i], f.p[i], f.mass[i], b.kind, sys.nextId++);
                }
            }
            else if (f.kind[i] == b.kind && d < -b.depth())
            {
                if (b.kind == Kind::inlet) // a lidded inlet drawn backwards: the lattice wraps round
                    f.x[i][0] = b.xAt(d + b.depth());
                else
                {
                    remove[i] = 1;
                    ++k.removed;
                }
            }
            break;
        }
        if (remove[i] || f.kind[i] != Kind::fluid) continue;
        for (int dim = 0; dim < D; ++dim)
            if (!(f.x[i][dim] >= sys.domainMin[dim] && f.x[i][dim] <= sys.domainMax[dim])) remove[i] = 1;
        if (remove[i])
            ++k.lost;
        else if (insideWall(sys, f.x[i]))
        {
            remove[i] = 1;
            ++k.intoWalls;
        }
    }
    remove.resize(f.size(), 0); // the buffer copies appended above are kept
    f.removeIf([&](std::size_t i) { return remove[i] != 0; });
}

} // namespace seep
