// Per-step work of the inlet/outlet buffers (see OpenBoundary.H): impose their state, then move
// particles between buffer and fluid after each step.
#pragma once

#include "System.H"

#include <cmath>

namespace seep {

// Buffer particles: hydrostatic pressure of the level held, and the normal velocity of the fluid
// Shepard-interpolated at the point h/2 in front of the plane at the particle's height (of the
// distances tried, 0, h/2, h and 2h, h/2 lost the least head across the interface of a soil
// column: 1.6 % against 3.5 %, 6 % and 12 %). Sampling at a fixed distance (not at each particle's mirror point) moves every particle
// of a row alike, so the buffer stays a regular lattice and its refills land exactly one buffer
// depth behind.
template<int D, class Kernel>
void imposeBufferState(System<D>& sys, const Kernel& kernel)
{
    if (sys.boundaries.empty()) return;
    auto& f = sys.fluid;
    const double support2 = kernel.support() * kernel.support();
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
            xs[0] = b.plane + (b.kind == Kind::inlet ? 1.0 : -1.0) * b.direction * 0.5 * sys.h;
            double sumVW = 0.0, sumUW = 0.0;
            sys.fluidCells.forEachCandidate(xs, [&](int j) {
                if (f.kind[j] != Kind::fluid) return;
                const double r2 = (xs - f.x[j]).squaredNorm();
                if (r2 >= support2) return;
                const double VW = f.mass[j] / f.rho[j] * kernel.W(std::sqrt(r2));
                sumVW += VW;
                sumUW += f.v[j][0] * VW;
            });
            Vec<D> v = Vec<D>::Zero();
            // With under a tenth of a kernel of water around the sample point there is no
            // meaningful velocity to take over: the buffer then stands still.
            if (sumVW > 0.1) v[0] = sumUW / sumVW;
            f.v[i] = v;
            const double depth = std::max(0.0, b.level - f.x[i][1]);
            f.p[i] = eos.rho0 * gMag * depth;
            f.rho[i] = eos.density(f.p[i]);
            break;
        }
    }
}

// After a step: buffer particles that crossed into the domain become fluid (inlet: a copy is put
// one buffer depth behind), fluid that crossed an outlet plane joins its buffer, and particles
// that left a buffer's far end or the domain box are removed. Crossings are counted as volume.
template<int D>
void exchangeWithBuffers(System<D>& sys)
{
    auto& f = sys.fluid;
    const double rho0 = sys.constants.eos.rho0;
    const std::size_t n = f.size();
    std::vector<char> remove(n, 0);

    for (std::size_t i = 0; i < n; ++i)
    {
        const double volume = f.mass[i] / rho0;
        for (const OpenBoundary& b : sys.boundaries)
        {
            const double s = b.s(f.x[i][0]);
            if (b.kind == Kind::inlet)
            {
                if (f.kind[i] == Kind::inlet && b.claims(f.x[i][0]))
                {
                    if (s >= 0.0) // entered the domain
                    {
                        f.kind[i] = Kind::fluid;
                        sys.counters.volumeIn += volume;
                        Vec<D> xNew = f.x[i];
                        xNew[0] -= b.direction * b.depth();
                        f.add(xNew, f.v[i], f.rho[i], f.p[i], f.mass[i], Kind::inlet, sys.nextId++);
                    }
                    else if (s < -b.depth()) // drawn backwards out of the buffer: wrap around
                        f.x[i][0] += b.direction * b.depth();
                }
                else if (f.kind[i] == Kind::fluid && s < 0.0 && b.claims(f.x[i][0]))
                {
                    remove[i] = 1;
                    sys.counters.volumeIn -= volume;
                    ++sys.counters.removedAtInlet;
                }
            }
            else if (b.claims(f.x[i][0]))
            {
                if (f.kind[i] == Kind::fluid && s >= 0.0)
                {
                    f.kind[i] = Kind::outlet;
                    sys.counters.volumeOut += volume;
                }
                else if (f.kind[i] == Kind::outlet && s < 0.0)
                {
                    // water flowing back into the domain: the buffer refills one depth downstream
                    // so that it keeps holding the level (as the inlet does)
                    f.kind[i] = Kind::fluid;
                    sys.counters.volumeOut -= volume;
                    if (f.x[i][1] < b.level)
                    {
                        Vec<D> xNew = f.x[i];
                        xNew[0] += b.direction * b.depth();
                        f.add(xNew, f.v[i], f.rho[i], f.p[i], f.mass[i], Kind::outlet, sys.nextId++);
                    }
                }
                else if (f.kind[i] == Kind::outlet && s >= b.depth())
                {
                    remove[i] = 1;
                    ++sys.counters.removedAtOutlet;
                }
            }
        }
        if (remove[i]) continue;
        for (int d = 0; d < D; ++d)
            if (!(f.x[i][d] >= sys.domainMin[d] && f.x[i][d] <= sys.domainMax[d])) remove[i] = 1;
        if (remove[i]) ++sys.counters.lost;
    }
    remove.resize(f.size(), 0); // the buffer copies appended above are kept
    f.removeIf([&](std::size_t i) { return remove[i] != 0; });
}

} // namespace seep
