/*---------------------------------------------------------------------------*\
Description
    The inlet and outlet buffers as boundary conditions (boundaries/OpenBoundary.H has their
    rules): at the start of each step the level of its levelTable; before each rate evaluation
    the state of its buffer particles; after each step the exchanges at the plane and the refill
    of its rows. One condition a buffer; buffers' bands may not overlap along x (checked when the
    blocks are read), so that each particle belongs to one at most.

See also
    boundaries/BoundaryCondition.H, src/caseSetup/blocks/OpenBoundaryBlock.C
\*---------------------------------------------------------------------------*/
#pragma once

#include "BoundaryCondition.H"
#include "OpenBoundary.H"
#include "RateEvaluator.H"
#include "System.H"

#include <algorithm>
#include <cmath>
#include <vector>

namespace seep {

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
        const double VW = f.mixtureVolume(std::size_t(j)) * kernel.W(std::sqrt(r2));
        sumVW += VW;
        sumUW += f.v[j][0] * VW;
    });
    return sumVW > 0.1 ? sumUW / sumVW : 0.0;
}

template<int D>
class OpenBoundaryCondition final : public BoundaryCondition<D>
{
public:
    explicit OpenBoundaryCondition(const OpenBoundary& b) : b_(b) {}

    const std::string& name() const override { return b_.name; }
    double volumeThrough() const override { return through_; }
    bool countsInflow() const override { return b_.kind == Kind::inlet; }
    double highestLevel() const override
    {
        double highest = b_.level;
        for (const auto& [t, level] : b_.levelTable) highest = std::max(highest, level);
        return highest;
    }

    // The level of a levelTable for the step that starts at `time`.
    void startStep(System<D>&, double time) override { b_.level = b_.levelAt(time); }

    // Buffer particles: the pressure of water at rest under the level held, rho0 g (level - y),
    // and the water's velocity along x at the plane, at the particle's height. Sampling at one
    // place, not at each particle's mirror point, moves every particle of a row alike, so a row
    // stays a regular lattice (refill). At the plane rather than further in: the further in, the
    // more head is lost across the buffers (docs/stability.md, "The open inlet", has the soil
    // columns' figures). The pressure is imposed, not taken from the water in front: a buffer that
    // follows the water's own gradient there has no level to return to (docs/stability.md).
    void imposeState(System<D>& sys, const RateEvaluator<D>& kernel) const override
    {
        auto& f = sys.fluid;
        const auto& eos = sys.constants.eos;
        const double gMag = sys.gravity();
        const long n = long(f.size());
        const OpenBoundary& b = b_;

#pragma omp parallel for schedule(static)
        for (long i = 0; i < n; ++i)
        {
            if (f.kind[i] != b.kind || !b.claims(f.x[i][0])) continue;
            Vec<D> xs = f.x[i];
            xs[0] = b.plane;
            f.v[i] = Vec<D>::Zero();
            f.v[i][0] = waterVelocityX(sys, kernel, xs);
            f.p[i] = eos.rho0 * gMag * std::max(0.0, b.level - f.x[i][1]);
            f.rho[i] = eos.density(f.p[i]);
        }
    }

    // Water that crossed the plane into the reservoir joins the buffer (counted out of the domain),
    // buffer particles that crossed it into the domain become water (counted in), and those past
    // the buffer's far end are flagged for removal.
    void exchange(System<D>& sys, std::vector<char>& remove) override
    {
        auto& f = sys.fluid;
        const double rho0 = sys.constants.eos.rho0;
        auto& k = sys.counters;
        const OpenBoundary& b = b_;
        // volume counted positive in the flow direction: into the domain at inlets, out at outlets
        const auto count = [&](double volumeIntoDomain) {
            if (b.kind == Kind::inlet)
                k.volumeIn += volumeIntoDomain, through_ += volumeIntoDomain;
            else
                k.volumeOut -= volumeIntoDomain, through_ -= volumeIntoDomain;
        };
        const std::size_t n = f.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!b.claims(f.x[i][0]) || (f.kind[i] != Kind::fluid && f.kind[i] != b.kind)) continue;
            const double volume = f.mass[i] / rho0;
            const double d = b.intoDomain(f.x[i][0]);
            if (f.kind[i] == Kind::fluid && d < 0.0)
            {
                count(-volume);
                f.kind[i] = b.kind; // into the reservoir: it joins the buffer
            }
            else if (f.kind[i] == b.kind && d >= 0.0)
            {
                count(volume);
                f.kind[i] = Kind::fluid;
                ++k.emitted;
            }
            else if (f.kind[i] == b.kind && d < -b.depth())
            {
                remove[i] = 1;
                ++k.removed;
            }
        }
    }

    // Keeps each row of a buffer full at its far end: where the rearmost particle of a row has moved
    // a spacing or more away from the far end, particles are added a spacing behind it. A row moves
    // rigidly (imposeState), so it stays a lattice; water that joined the buffer at the plane
    // moves with it and leaves again as it came, without copies (a copy per emission would pile up
    // at the far end for a particle that crosses the plane back and forth).
    void refill(System<D>& sys) override
    {
        const OpenBoundary& b = b_;
        auto& f = sys.fluid;
        const auto& eos = sys.constants.eos;
        const int rows = b.rows();
        if (rows <= 0) return;
        std::vector<double> rear(rows, 0.0); // d of the rearmost particle of each row (0: none)
        std::vector<long> rearIndex(rows, -1);
        const std::size_t n = f.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            if (f.kind[i] != b.kind || !b.claims(f.x[i][0])) continue;
            const int r = b.rowOf(f.x[i][1]);
            if (r < 0 || r >= rows) continue;
            const double d = b.intoDomain(f.x[i][0]);
            if (d < rear[r])
            {
                rear[r] = d;
                rearIndex[r] = long(i);
            }
        }
        const double tolerance = 1e-9 * b.dp;
        for (int r = 0; r < rows; ++r)
        {
            const long k = rearIndex[r];
            const Vec<D> x0 = k >= 0 ? f.x[k] : Vec<D>::Zero();
            const Vec<D> v0 = k >= 0 ? f.v[k] : Vec<D>::Zero();
            // the row's volume per particle, m / rho: dp^D at the pressure blockParticles filled
            // it at (FluidBlock.C: water fills its lattice cell), kept by the particles added
            const double volume = k >= 0 ? f.mass[k] / f.rho[k] : std::pow(b.dp, D);
            for (double d = rear[r] - b.dp; d >= -b.depth() - tolerance; d -= b.dp)
            {
                Vec<D> x = x0;
                x[0] = b.xAt(d);
                x[1] = b.rowHeight(r);
                const double p = eos.rho0 * sys.gravity() * std::max(0.0, b.level - x[1]);
                const double rho = eos.density(p);
                f.add(x, v0, rho, p, volume * rho, b.kind, sys.nextId++);
            }
        }
    }

private:
    OpenBoundary b_;
    double through_ = 0.0; // volumeThrough()
};

} // namespace seep
