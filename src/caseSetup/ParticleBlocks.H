/*---------------------------------------------------------------------------*\
Description
    system/blockParticlesDict: the resolution dp, the geometry blocks that become particles, the
    inlet/outlet buffers and the domain box. Each block's `type` selects its block type from
    BlockTypeTable (blocks/: fluid, soil, wall, inlet, outlet; each file says its entries). After
    every block: the overlap check (BlockOverlaps.H) and the warnings about levels against the
    dam's crest and base.

Usage
    dp      0.25;
    blocks
    {
        dam      { type soil;  box (0 0) (5 10); zone dam; }
        base     { type wall;  box (-7 -0.75) (8 0); }
        upstream { type inlet; plane 0; level 10; }
    }
    domain  (-8 -1) (9 15);   // optional: water beyond it is removed and counted lost
\*---------------------------------------------------------------------------*/
#pragma once

#include "BlockGeometry.H"
#include "BoundaryCondition.H"
#include "CaseSettings.H"
#include "Dictionary.H"
#include "OpenBoundary.H"
#include "ParticleTable.H"
#include "Region.H"

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace seep {

struct ParticleBlocks
{
    double dp = 0.1;
    std::vector<OpenBoundary> boundaries; // the inlets and outlets (seepPotentialFoam reads them)
    std::vector<std::shared_ptr<BoundaryCondition<2>>> conditions; // of every block that has one
    std::vector<std::array<Point2, 2>> thinWalls;                  // the sheet piles' segments
    std::vector<Region> drains;                                    // the drains' regions
    bool hasDomain = false;
    Box2 domain;
};

struct SoilBlock
{
    std::string name;
    const SoilZone* zone; // in the settings the blocks were read with
    Box2 box;             // its bounds
    Region region;        // its box or polygon
};

// The soil blocks, in file order (seepPotentialFoam's geometry); their zones must exist.
std::vector<SoilBlock> readSoilBlocks(const Dictionary& d, const CaseSettings& settings);

// The lattice points of the drains' regions (System::drainX: they complete the soil's kernel sum
// beside a drain, soil/SoilCoupling.H).
std::vector<Vec<2>> drainPoints(const std::vector<Region>& drains, double dp);

// Reads the dictionary and the open boundaries (the solver needs these).
ParticleBlocks readParticleBlocks(const Dictionary& d, const CaseSettings& settings);

// Fills the lattice of every block (fluid, soil, wall, inlet and outlet buffers); caseDir is where
// a fluid block with `surface seepPotentialFoam;` finds the steady solution.
ParticleTable generateParticles(const Dictionary& d, const CaseSettings& settings,
                                const std::filesystem::path& caseDir);

} // namespace seep
