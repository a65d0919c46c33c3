// system/blockParticlesDict: the resolution dp, the geometry blocks that become particles, the
// inlet/outlet buffers and the domain box. Blocks are boxes on the lattice of spacing dp:
//   fluid   box (x0 y0) (x1 y1); level Y (free surface for the hydrostatic start; default top);
//           U (ux uy) (initial velocity, default 0); or instead of level and U
//           `surface seepPotentialFoam;`: the water of the steady seepage solution in the box (below
//           its free surface, with its pressure and Darcy velocity; run seepPotentialFoam first)
//   soil    box ...; zone NAME (a zone of constant/porousProperties)
//   wall    box ...; either filled with dummy particles, or with `sides (bottom left right top)`
//           the box is the space they enclose and `layers N` dummy layers are put outside those sides
//   inlet   plane X; direction +1|-1 (flow along x); level Y; layers N; base Y0; top Y1 (the
//           buffer is filled from base to min(level, top): a top below the level is a closed
//           conduit under pressure)
//   outlet  the same; the buffer lies downstream of the plane
#pragma once

#include "CaseSettings.H"
#include "Dictionary.H"
#include "OpenBoundary.H"
#include "ParticleTable.H"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace seep {

struct Box2
{
    std::array<double, 2> lower{}, upper{};
};

struct ParticleBlocks
{
    double dp = 0.1;
    std::vector<OpenBoundary> boundaries;
    bool hasDomain = false;
    Box2 domain;
};

struct SoilBlock
{
    std::string name;
    const SoilZone* zone; // in the settings the blocks were read with
    Box2 box;
};

// The soil blocks, in file order (seepPotentialFoam's geometry); their zones must exist.
std::vector<SoilBlock> readSoilBlocks(const Dictionary& d, const CaseSettings& settings);

// Reads the dictionary and the open boundaries (the solver needs these).
ParticleBlocks readParticleBlocks(const Dictionary& d, const CaseSettings& settings);

// Fills the lattice of every block (fluid, soil, wall, inlet and outlet buffers); caseDir is where
// a fluid block with `surface seepPotentialFoam;` finds the steady solution.
ParticleTable generateParticles(const Dictionary& d, const CaseSettings& settings,
                                const std::filesystem::path& caseDir);

} // namespace seep
