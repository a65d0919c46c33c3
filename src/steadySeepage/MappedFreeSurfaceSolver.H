/*---------------------------------------------------------------------------*\
Description
    Steady free-surface seepage for any flow law (Darcy, Ergun) by the trial free surface method on
    a boundary-fitted grid: the wet region 0 <= y <= s(x) is meshed with bilinear quadrilaterals
    (columns at fixed x, nodes spread evenly up to s(x)); div(K(|grad h|) grad h) = 0 is solved by
    Galerkin finite elements with no flow through the base and the trial surface, the head fixed on
    the faces (H1 upstream; H2 below the tail water and h = y on the seepage face above it); then the
    surface moves to where the pressure is zero, s <- h(x, s). The head-dependent conductivity of the
    Ergun law (SeepageLaw) is updated in the same loop (Picard iteration). The exit point E is held
    during that loop and found outside it by the secant method, as the E at which the settled surface,
    extrapolated with the tangential exit law s ~ E + b sqrt(L - x), meets the face at E (moving E
    with the surface is unstable on fine grids). Each grid starts from the one half as fine.
\*---------------------------------------------------------------------------*/
#pragma once

#include "SteadySolution.H"

#include <ostream>

namespace seep {

struct FreeSurfaceIteration
{
    double tolerance = 1e-8; // stop when no surface node moves by more than this times H1
    int maxIterations = 20000;
    double relaxation = 1.0; // surface update s <- s + relaxation (h - s)
};

// nx columns, ny element rows in the wet region; the result is sampled on the nx x ny rectangular
// grid over [0, L] x [0, H1]. Progress lines go to `log` when given.
SteadySolution solveMappedFreeSurface(const SeepageProblem& problem, int nx, int ny,
                                      const FreeSurfaceIteration& control, std::ostream* log = nullptr);

} // namespace seep
