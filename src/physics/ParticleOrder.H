/*---------------------------------------------------------------------------*\
Description
    Water particles kept in the order of their neighbour cells, so that the neighbours of a particle
    lie close together in memory (and in cache) however the flow has mixed them. A sort moves every
    per-particle array once; every `sortInterval` steps its cost is a small share of a step.
\*---------------------------------------------------------------------------*/
#pragma once

#include "System.H"

namespace seep {

constexpr long sortInterval = 100; // steps between two sorts

template<int D>
void sortByCell(System<D>& sys)
{
    sys.fluidCells.build(sys.fluid.x);
    sys.fluid.permute(sys.fluidCells.order());
}

} // namespace seep
