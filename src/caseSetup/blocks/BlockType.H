/*---------------------------------------------------------------------------*\
Description
    A block type of system/blockParticlesDict (`type fluid;`, `soil`, `wall`, `inlet`,
    `outlet`): how a block of that type fills its particles on the dp lattice, what it is made
    of (which decides what it may share space with: blocks/BlockOverlaps.H), the open boundary it
    stands for and the boundary condition it imposes during the run, if any. Selected by `type` from BlockTypeTable;
each type is one file of this folder with its registration line.

Usage
    A new block type, in blocks/MyBlock.C:

        class MyBlock final : public BlockType
        {
        public:
            BlockMaterial material() const override { return BlockMaterial::wall; }
            void generate(const std::string& name, const Dictionary& b, BlockBuild& build) const override
            {
                b.checkKeywords({"type", "box", ...});
                ... build.add(x, U, p, rho, mass, porosity, Kind::wall, zone) ...
            }
        };
        SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(BlockTypeTable, myBlock, [] { return std::make_unique<MyBlock>(); })

See also
    ParticleBlocks.H (the dictionary, the checks after every block), blocks/BlockGeometry.H
\*---------------------------------------------------------------------------*/
#pragma once

#include "BlockGeometry.H"
#include "BoundaryCondition.H"
#include "CaseSettings.H"
#include "Dictionary.H"
#include "OpenBoundary.H"
#include "ParticleTable.H"
#include "Region.H"
#include "RunTimeSelectionTable.H"
#include "SteadyDomain.H"

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace seep {

// What a block's particles are: water may share the soil's space (its pores), and so may a wall
// (a cut-off wall); nothing else shares space. A drain has no particles: it takes its space from
// the soil and the water of other blocks (BlockBuild::drained). A thin wall (a sheet pile) is a
// line: it takes no space, and its dummies are made by the solver (walls/ThinWalls.H).
enum class BlockMaterial { water, soil, wall, drain, thinWall };

// A straight piece of a thin wall, from one end to the other.
using ThinWallSegment = std::array<Point2, 2>;

// What the blocks of one dictionary build together: the particle table, and what the checks
// after the last block need (the dam's extent, the open boundaries and their dictionaries).
struct BlockBuild
{
    const CaseSettings& settings;
    std::filesystem::path caseDir; // where `surface seepPotentialFoam` finds the steady solution
    double dp;
    int support; // dp layers of the kernel support (2h)
    ParticleTable& table;
    long nextId = 0;

    std::optional<Box2> domain;               // system/blockParticlesDict's domain, if it has one
    std::vector<Box2> soilBounds, solidWalls; // bounds of the soil, filled walls and piles: the dam (warnAboutCrest)
    std::vector<Region> drains;               // read before any block is filled
    std::vector<OpenBoundary> open;
    std::vector<const Dictionary*> openDicts;

    // Adds one particle with the next id.
    void add(const Vector3& x, const Vector3& U, double p, double rho, double mass, double porosity, Kind kind,
             long zone = -1)
    {
        table.add(x, U, p, rho, mass, porosity, long(kind), nextId++, zone);
    }
    // Whether a lattice point lies in a drain, where neither soil nor water is filled.
    bool drained(const Point2& x) const
    {
        for (const Region& d : drains)
            if (d.contains(x[0], x[1])) return true;
        return false;
    }
    // Mass of a dummy wall particle: rho0 dp^2.
    double wallMass() const { return settings.constants.eos.rho0 * dp * dp; }
    // Mass of water that fills its lattice cell at density rho: rho dp^2, so that its volume m/rho
    // is the cell at any depth and the water's kernel sum of volumes is 1 (docs/model.md section 1).
    double waterMass(double rho) const { return rho * dp * dp; }
};

// What the blocks of one dictionary tell seepPotentialFoam (CaseSteadyDomain.H): the soil zones,
// walls, drains and reservoirs of the cross-section, and the regions that open water cannot fill.
struct SteadyBuild
{
    const CaseSettings& settings;
    double dp;
    int support;
    SteadyDomain& domain;
    std::optional<Box2> box;              // system/blockParticlesDict's domain, if it has one
    std::vector<Region> solid;            // soil, walls and drains: not open water
    std::vector<Region> soil;             // the zones' regions, as domain.zones
    std::vector<OpenBoundary> reservoirs; // the open boundaries behind domain.reservoirs, in order
    std::vector<const Dictionary*> reservoirDicts;
    double levelsAt = 0.0; // the time at which a levelTable's level is taken (seepPotentialDict levelsAt)
    // a transient solution: a reservoir keeps its levelTable and covers what its highest level does
    bool transient = false;
};

class BlockType
{
public:
    virtual ~BlockType() = default;
    virtual BlockMaterial material() const = 0;
    // Fills the particles of block `name` (dictionary b) into build.table, after checking b.
    virtual void generate(const std::string& name, const Dictionary& b, BlockBuild& build) const = 0;
    // The inlet or outlet the block is, for the solver (read without generating); none by default.
    virtual std::optional<OpenBoundary> boundary(const std::string&, const Dictionary&, double /*dp*/,
                                                 int /*support*/) const
    {
        return std::nullopt;
    }
    // The boundary condition the block imposes during the run (boundaries/BoundaryCondition.H);
    // none by default.
    virtual std::shared_ptr<BoundaryCondition<2>> condition(const std::string&, const Dictionary&, double /*dp*/,
                                                            int /*support*/) const
    {
        return nullptr;
    }
    // The segments of the thin wall the block is (walls/ThinWalls.H); none by default.
    virtual std::vector<ThinWallSegment> thinWalls(const Dictionary&, double /*dp*/,
                                                   const std::optional<Box2>& /*domain*/) const
    {
        return {};
    }
    // What the block is in the steady problem (a zone, a wall, a drain, a reservoir); nothing by
    // default (water blocks: the steady solution fills the soil itself).
    virtual void steady(const std::string&, const Dictionary&, SteadyBuild&) const {}
};

using BlockTypeTable = RunTimeSelectionTable<BlockType>;

// The type of block b (its `type`, an error listing the registered ones if unknown).
std::unique_ptr<BlockType> makeBlockType(const Dictionary& b);

} // namespace seep
