/*---------------------------------------------------------------------------*\
Description
    After each step: the exchanges of the boundary conditions (boundaries/BoundaryCondition.H),
    the removal of water that left the domain box, the walls' impermeability
    (walls/WallContact.H, walls/ThinWalls.H), all counted as the log reports them, then the conditions' refills.
    Water that leaves the automatic domain box escaped through a wall or was flung out: the run
    diverged (DivergenceError); with `domain` given it is removed and counted lost.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Divergence.H"
#include "System.H"
#include "WallContact.H"

#include <sstream>
#include <vector>

namespace seep {

template<int D>
void exchangeAfterStep(System<D>& sys)
{
    auto& f = sys.fluid;
    auto& k = sys.counters;
    const std::size_t n = f.size();
    std::vector<char>& remove = sys.removeFlags;
    remove.assign(n, 0);
    for (const auto& c : sys.conditions) c->exchange(sys, remove);

    long lost = 0, intoWalls = 0, putBack = 0, offPiles = 0, removed = 0, escaped = -1;
#pragma omp parallel for schedule(static) reduction(+ : lost, intoWalls, putBack, offPiles, removed) reduction(max : escaped)
    for (long i = 0; i < long(n); ++i)
    {
        if (remove[i] || f.kind[i] != Kind::fluid)
        {
            removed += remove[i];
            continue;
        }
        for (int dim = 0; dim < D; ++dim)
            if (!(f.x[i][dim] >= sys.domainMin[dim] && f.x[i][dim] <= sys.domainMax[dim])) remove[i] = 1;
        if (remove[i] && !sys.removeOutsideDomain)
            escaped = i;
        else if (remove[i])
            ++lost;
        else
            switch (keepOutOfWalls(sys, std::size_t(i)))
            {
            case WallContact::none:
                if (!sys.thinWalls.empty() && sys.thinWalls.keepFrom(f, std::size_t(i))) ++offPiles;
                break;
            case WallContact::putBack:
                ++putBack;
                break;
            case WallContact::inside:
                remove[i] = 1;
                ++intoWalls;
                break;
            }
        removed += remove[i];
    }
    if (escaped >= 0)
    {
        std::ostringstream m;
        m << particleState(f, std::size_t(escaped)) << ": it left the domain box (" << sys.domainMin.transpose()
          << ") to (" << sys.domainMax.transpose()
          << "), through a wall or flung out (give `domain` in blockParticlesDict to remove such water instead)";
        throw DivergenceError(m.str(), escaped);
    }
    k.lost += lost;
    k.intoWalls += intoWalls;
    k.keptOutOfWalls += putBack;
    k.keptOffPiles += offPiles;
    if (removed > 0) f.removeIf([&](std::size_t i) { return remove[i] != 0; });
    for (const auto& c : sys.conditions) c->refill(sys);
}

} // namespace seep
