/*---------------------------------------------------------------------------*\
Description
    The particles of two blocks of system/blockParticlesDict must not fill the same space, except
    water in soil (mixture theory: the water in the pores) and a wall in soil (a cut-off wall). Two lattices of spacing
    dp that overlap come within dp/sqrt(2) of each other, while the nearest neighbour of a lattice is dp away: two
    particles of different blocks closer than 0.75 dp mean the blocks overlap.
\*---------------------------------------------------------------------------*/
#pragma once

#include "BlockType.H"
#include "Dictionary.H"
#include "ParticleTable.H"

#include <cstddef>
#include <string>
#include <vector>

namespace seep {

// The rows [first, end) of the table that one block made.
struct BlockRows
{
    std::string name;
    std::string type; // its `type` (fluid, soil, wall, inlet, outlet, ...)
    BlockMaterial material;
    SourcePosition where;
    std::size_t first = 0, end = 0;
};

// InputError at the later block of the first pair that overlaps (both named, with the number of
// particles and the first place where they do).
void checkBlockOverlaps(const ParticleTable& table, const std::vector<BlockRows>& blocks, double dp);

} // namespace seep
