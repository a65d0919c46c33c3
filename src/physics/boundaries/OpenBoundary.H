/*---------------------------------------------------------------------------*\
Description
    Inlet and outlet buffers (docs/model.md section 5): each stands for a reservoir at
    rest whose free surface is at `level`, beyond a plane normal to x. The buffer is a band
    `layers * dp` deep behind the plane, filled up to the level (or a lid `top`). Its particles are
    not integrated: they carry the pressure of water at rest under the level, rho0 g (level - y),
    and move along x with the water's velocity just in front of the plane (the water decides how
    much flows, the reservoir holds the level).
    After each step (OpenBoundaryCondition.H), the same rules for inlet and outlet:
     - a buffer particle that crossed the plane into the domain becomes water (counted in);
     - water that crossed the plane into the reservoir joins the buffer (counted out) and moves
       with it, so back-flow is taken up as it would be by a reservoir, and given back unchanged;
     - buffer particles that pass the buffer's far end are removed, and each row of the buffer is
       refilled at its far end where its rearmost particle has moved a spacing away from it.
    Every particle of a row gets the same velocity, so a row is a rigid lattice and the refills land
    exactly a spacing behind. (docs/stability.md, "The open inlet": the designs this one replaced,
    and its measured reservoir level and inflow against outflow on the Darcy dam.)
    A level that varies in time (`levelTable`, e.g. a rapid drawdown) is set at the start of each
    step: the buffer's pressure follows it, rows above it are no longer refilled, so the water above
    it drains back through the plane and out at the buffer's far end.
    Inlet and outlet differ only in which side of the plane the reservoir lies: `direction` (+1 or
    -1 along x) is the flow direction, the inlet's reservoir is upstream, the outlet's downstream,
    and in the log and flowRate, inflow counts at inlets and outflow at outlets.
\*---------------------------------------------------------------------------*/
#pragma once

#include "TimeTable.H"

#include "Particles.H"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace seep {

struct OpenBoundary
{
    std::string name;
    Kind kind = Kind::inlet;
    double plane = 0.0;     // x of the plane
    double direction = 1.0; // flow direction along x
    double level = 0.0;     // free-surface height held (y) now
    // (time, level) pairs when the level varies: linear between them, constant beyond the ends
    std::vector<std::pair<double, double>> levelTable;
    double base = 0.0; // y of the bottom of the buffer
    double top = 0.0;  // y above which the buffer holds no particles (a lid), >= base
    int layers = 4;
    double dp = 0.1;

    double depth() const { return layers * dp; }
    double levelAt(double t) const { return levelTable.empty() ? level : tableValueAt(levelTable, t); }
    // The buffer's lattice rows: heights base + (r + 1/2) dp up to the level (or the lid).
    int rows() const { return int(std::lround((std::min(level, top) - base) / dp)); }
    double rowHeight(int r) const { return base + (r + 0.5) * dp; }
    int rowOf(double y) const { return int(std::floor((y - base) / dp)); }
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
    double volumeIn = 0.0;   // through inlet planes, positive into the domain
    double volumeOut = 0.0;  // through outlet planes and into drains, positive out of the domain
    long emitted = 0;        // buffer particles that became water
    long removed = 0;        // buffer particles that left the buffer's far end
    long lost = 0;           // water particles that left the domain box elsewhere
    long intoWalls = 0;      // water particles found inside a wall that could not be put back (removed)
    long keptOutOfWalls = 0; // water particles put back on a wall's face (WallContact.H)
    long drained = 0;        // water particles that entered a drain (blocks/DrainBlock.C)
    long keptOffPiles = 0;   // steps of water particles undone or stopped at a thin wall (walls/ThinWalls.H)
};

} // namespace seep
