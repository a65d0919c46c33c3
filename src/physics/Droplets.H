/*---------------------------------------------------------------------------*\
Description
    A water particle with no fluid or wall particle within its support is a droplet in air: at
    atmospheric pressure, so at the rest density. Continuity alone keeps the density it had when it
    left: a particle that leaves a wall loses the wall's share of its kernel on the way, so its
    density drops by up to a half, a tension it would bring back into the water it falls into
    (docs/stability.md, "Dam break hitting a wall").
\*---------------------------------------------------------------------------*/
#pragma once

#include "System.H"

namespace seep {

// After a step: droplets that the last rate evaluation found alone return to rho0 (p = 0).
template<int D>
void restoreDropletDensity(System<D>& sys)
{
    auto& f = sys.fluid;
    const double rho0 = sys.constants.eos.rho0;
    const long n = long(f.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
        if (f.kind[i] == Kind::fluid && f.isolated[i]) f.rho[i] = f.rho0[i] = rho0; // rho0[i]: Verlet's n-1
}

} // namespace seep
