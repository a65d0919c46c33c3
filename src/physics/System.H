/*---------------------------------------------------------------------------*\
Description
    Everything the equations act on: the particle sets, the physical constants, the open
    boundaries and the neighbour lists.
\*---------------------------------------------------------------------------*/
#pragma once

#include "BoundaryCondition.H"
#include "CellList.H"
#include "EquationOfState.H"
#include "OpenBoundary.H"
#include "Particles.H"
#include "ThinWalls.H"

#include <memory>
#include <vector>

namespace seep {

struct PhysicalConstants
{
    TaitEquationOfState eos;
    double mu = 1.0e-3; // dynamic viscosity [Pa s]
};

template<int D>
struct System
{
    FluidParticles<D> fluid;
    WallParticles<D> wall;
    SoilParticles<D> soil;
    ThinWalls<D> thinWalls; // sheet piles and other walls thinner than the support (walls/ThinWalls.H)
    // the boundary conditions of the water, in the order of their blocks (BoundaryCondition.H);
    // shared by copies of the system (the solver moves it, never copies it)
    std::vector<std::shared_ptr<BoundaryCondition<D>>> conditions;
    BoundaryCounters counters;

    PhysicalConstants constants;
    Vec<D> g = Vec<D>::Zero();
    double dp = 0.1;
    double h = 0.15; // the smoothing length of water at the lattice spacing dp
    // the largest smoothing length a particle takes, over h: 1 but for pore water, which spreads
    // through the soil's pores (soil/SoilCoupling.H)
    double hMaxOverH = 1.0;
    long nextId = 0;

    // Box that water may not leave. Given in blockParticlesDict (`domain`), it is where the
    // case's interest ends: water beyond it is removed and counted lost. Left automatic (the
    // particles' box with margins), water beyond it escaped through a wall or was flung out:
    // the run diverged (exchangeAfterStep throws DivergenceError).
    Vec<D> domainMin = Vec<D>::Zero(), domainMax = Vec<D>::Zero();
    bool removeOutsideDomain = false;

    // the drains' lattice points (blocks/DrainBlock.C, volume dp^D each), which complete the
    // soil's kernel sum beside a drain as the walls do (soil/SoilCoupling.H)
    std::vector<Vec<D>> drainX;

    CellList<D> fluidCells, soilCells;
    CellList<D, 1> wallCells, drainCells;
    std::vector<char> removeFlags; // exchangeAfterStep' work array, kept to allocate once

    bool hasSoil() const { return soil.size() > 0; }
    // Whether water fills the soil's pores (constant/porousProperties `waterInSoil pore`).
    bool poreWater() const { return fluid.use().pore; }
    double gravity() const { return g.norm(); }

    // Neighbour grids: the water's over the domain box; walls and soil are fixed, so theirs
    // cover only their own box (a support wider; points beyond fall to its border cells and
    // find nothing within reach) and are built once. `support` is the kernel's at h; the cells
    // take the largest a particle's can be.
    void setUpCellLists(double support)
    {
        support *= hMaxOverH;
        fluidCells.setGrid(domainMin, domainMax, support);
        const auto fixedGrid = [&](auto& cells, const std::vector<Vec<D>>& x) {
            if (x.empty())
                cells.setGrid(domainMin, domainMin, support); // one cell, never asked
            else
            {
                const auto [lo, hi] = boundingBox(x);
                cells.setGrid(lo - Vec<D>::Constant(support), hi + Vec<D>::Constant(support), support);
            }
            cells.build(x);
        };
        fixedGrid(wallCells, wall.x);
        fixedGrid(soilCells, soil.x);
        fixedGrid(drainCells, drainX);
        if (!thinWalls.empty()) thinWalls.setUp(wall, support);
    }
};

} // namespace seep
