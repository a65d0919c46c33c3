// Inlet and outlet buffers (shared/notes/model.md section 5). A buffer is a band of particles
// `layers * dp` deep behind a plane normal to x; water crosses the plane in the direction `e`
// (+1 or -1 along x). Buffer particles are not integrated: they carry the hydrostatic state of
// the level the boundary holds, and move with the normal velocity of the fluid just in front of
// the plane (the fluid decides how much water flows, the buffer holds the level).
//  - inlet:  buffer on the upstream side; a buffer particle that crosses the plane becomes fluid
//            and is replaced one buffer depth behind; fluid that flows back through it is removed.
//  - outlet: buffer on the downstream side; fluid that crosses the plane joins the buffer, buffer
//            particles leaving its far end are removed, and those flowing back become fluid and
//            (below the level) are replaced one buffer depth downstream.
#pragma once

#include "Particles.H"

#include <string>

namespace seep {

struct OpenBoundary
{
    std::string name;
    Kind kind = Kind::inlet;
    double plane = 0.0;     // x of the plane
    double direction = 1.0; // flow direction along x
    double level = 0.0;     // free-surface height held (y)
    double base = 0.0;      // y of the bottom of the buffer
    double top = 0.0;       // y above which the buffer holds no particles (a lid), >= base
    int layers = 4;
    double dp = 0.1;

    double depth() const { return layers * dp; }
    // Signed distance along the flow direction from the plane.
    double s(double x) const { return direction * (x - plane); }
    // The buffer band with a margin of two spacings on both sides: a buffer particle of this
    // boundary is always inside it (particles move less than dp per step).
    bool claims(double x) const
    {
        const double si = s(x);
        return kind == Kind::inlet ? (si >= -depth() - 2.0 * dp && si < 2.0 * dp)
                                   : (si >= -2.0 * dp && si < depth() + 2.0 * dp);
    }
};

// Net volume (per unit width in 2-D) that crossed each boundary, counted from particle crossings.
struct BoundaryCounters
{
    double volumeIn = 0.0;  // inlet planes, positive into the domain
    double volumeOut = 0.0; // outlet planes, positive out of the domain
    long removedAtOutlet = 0;
    long removedAtInlet = 0; // fluid that flowed back out through an inlet
    long lost = 0;           // particles that left the domain box elsewhere
};

} // namespace seep
