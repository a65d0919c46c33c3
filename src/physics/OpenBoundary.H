// Inlet and outlet buffers (shared/notes/model.md section 5): each stands for a reservoir at
// rest whose free surface is at `level`, beyond a plane normal to x. The buffer is a band
// `layers * dp` deep behind the plane, filled up to the level (or a lid `top`). Its particles are
// not integrated: they carry the hydrostatic pressure of the level and move along x with the
// water's velocity just in front of the plane (the water decides how much flows, the reservoir
// holds the level).
// After each step:
//  - a buffer particle that crossed the plane into the domain becomes water (counted in), and a
//    copy takes its place one buffer depth further back, so the reservoir stays full;
//  - water that crossed an outlet plane joins the outlet's buffer on its way out (counted out),
//    and the outlet's buffer particles that leave its far end are removed;
//  - water that flowed back across an inlet plane is removed (counted out); the buffer of an
//    open inlet never moves backwards (OpenBoundaryState.H), that of a lidded one wraps round.
// So each inlet row stays a regular lattice whose copies land exactly one depth behind.
// Inlet and outlet differ only in which side of the plane the reservoir lies: `direction` (+1 or
// -1 along x) is the flow direction, the inlet's reservoir is upstream, the outlet's downstream,
// and in the log and flowRate, inflow counts at inlets and outflow at outlets.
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
    // Distance from the plane into the domain (negative inside the buffer).
    double intoDomain(double x) const { return kind == Kind::inlet ? s(x) : -s(x); }
    // x of a point `d` into the domain from the plane.
    double xAt(double d) const { return plane + (kind == Kind::inlet ? d : -d) * direction; }
    // The buffer band and two spacings beyond it on either side (water particles move less than
    // dp per step, so one that crossed the plane is still inside).
    bool claims(double x) const
    {
        const double d = intoDomain(x);
        return d >= -depth() - 2.0 * dp && d < 2.0 * dp;
    }
};

// Net volume (per unit width in 2-D) that crossed the boundaries, from the particles emitted and
// removed there, and the particle counts.
struct BoundaryCounters
{
    double volumeIn = 0.0;  // through inlet planes, positive into the domain
    double volumeOut = 0.0; // through outlet planes, positive out of the domain
    long emitted = 0;       // buffer particles that became water
    long removed = 0;       // outlet buffer particles that left the buffer's far end
    long lost = 0;          // water particles that left the domain box elsewhere
    long intoWalls = 0;     // water particles found inside a wall (and removed)
};

} // namespace seep
