/*---------------------------------------------------------------------------*\
Description
    What seepPotentialFoam reads from a case: the dam geometry and soil from the same dictionaries
    that blockParticles and seepSphFoam read (system/blockParticlesDict, constant/porousProperties,
    constant/transportProperties, constant/g), and its own controls from system/seepPotentialDict
    (optional):
      cells          (nx ny);        grid over the soil block's width and the upstream depth H1
      method         trialSurface;   trialSurface (any law) | Baiocchi (Darcy law only)
      tolerance      1e-8;           surface change per iteration, relative to H1
      maxIterations  20000;          per trial exit point
\*---------------------------------------------------------------------------*/
#pragma once

#include "MappedFreeSurfaceSolver.H"
#include "SeepageProblem.H"

#include <filesystem>
#include <string>

namespace seep {

struct SeepageCase
{
    SeepageProblem problem;
    double x0 = 0, y0 = 0; // the soil block's upstream face and base in case coordinates
    double top = 0;        // the block's top above its base
    std::string zoneName, lawName;
    double rho0 = 1000.0, g = 9.81; // for the pressure written to head.vti
    int nx = 40, ny = 80;
    std::string method = "trialSurface";
    FreeSurfaceIteration iteration;
};

// Throws InputError naming the file, line and keyword of what cannot be solved.
SeepageCase readSeepageCase(const std::filesystem::path& caseDir);

} // namespace seep
