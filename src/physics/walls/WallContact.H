/*---------------------------------------------------------------------------*\
Description
    Impermeable walls, kinematically. The walls are lattices of dummy particles: the solid is the
    union of their cells of side dp. Their pressure (WallPressure.H) keeps water out in all but the
    hardest impacts; where it does not, a particle that ended a step inside a cell is put back on
    the face it crossed, with its velocity across that face removed (v . n = 0, the wall's
    condition). The particle is removed (and counted) only where it cannot be put back. The case
    that needs it is in docs/stability.md, "Dam break hitting a wall".
\*---------------------------------------------------------------------------*/
#pragma once

#include "System.H"

#include <cmath>

namespace seep {

// The dummy particle whose cell holds x, or -1.
template<int D>
int wallCellHolding(const System<D>& sys, const Vec<D>& x)
{
    int found = -1;
    const double half = 0.5 * sys.dp * (1.0 - 1e-9);
    sys.wallCells.forEachCandidate(x, [&](int w) {
        if (found < 0 && ((x - sys.wall.x[w]).cwiseAbs().array() < half).all()) found = w;
    });
    return found;
}

enum class WallContact { none, putBack, inside };

// After a step, for fluid particle i: `inside` if it is in a wall and could not be put back (it
// started the step inside one too), `putBack` if it was put back on the face it crossed. Touches
// particle i only, so that callers may run it in parallel.
template<int D>
WallContact keepOutOfWalls(System<D>& sys, std::size_t i)
{
    auto& f = sys.fluid;
    const int w = wallCellHolding(sys, f.x[i]);
    if (w < 0) return WallContact::none;
    const double half = 0.5 * sys.dp;
    bool crossed = false;
    for (int d = 0; d < D; ++d) // the faces of the cell that the step crossed
        if (std::abs(f.x0[i][d] - sys.wall.x[w][d]) >= half)
        {
            f.x[i][d] = f.x0[i][d];
            f.v[i][d] = 0.0;
            f.v0[i][d] = 0.0; // the Verlet scheme's next step starts from v0 (VerletIntegrator.H)
            crossed = true;
        }
    if (!crossed || wallCellHolding(sys, f.x[i]) >= 0) return WallContact::inside;
    return WallContact::putBack;
}

} // namespace seep
