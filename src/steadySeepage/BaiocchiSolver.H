/*---------------------------------------------------------------------------*\
Description
    The Darcy dam by Baiocchi's transformation (Baiocchi 1971): w(x,y) = integral from y to H1 of the
    pressure head psi. Then w >= 0, -lap w + 1 >= 0 and w (-lap w + 1) = 0 in (0,L) x (0,H1), with w
    known on the whole boundary (a linear obstacle problem, no free boundary left to iterate on):
      x = 0: (H1 - y)^2 / 2    x = L: (H2 - y)^2 / 2 below H2, 0 above    y = H1: 0
      y = 0: H1^2/2 (1 - x/L) + H2^2/2 x/L   (dw/dx on the base is minus the discharge over K: Charny)
    Discretised with the 5-point Laplacian and solved exactly by a primal-dual active set method.
    Valid for the Darcy law in a homogeneous rectangle only.
\*---------------------------------------------------------------------------*/
#pragma once

#include "SteadySolution.H"

namespace seep {

SteadySolution solveBaiocchi(const SeepageProblem& problem, int nx, int ny);

} // namespace seep
