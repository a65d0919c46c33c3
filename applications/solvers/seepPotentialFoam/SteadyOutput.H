/*---------------------------------------------------------------------------*\
Description
    What seepPotentialFoam writes to postProcessing/seepPotentialFoam/ (case coordinates):
      freeSurface.xy  the free surface, `#  x  y` columns like the freeSurface function object's
      seepage.dat     discharge, exit point, seepage face, method, grid, iterations, time (key value)
      head.vti        the grid for ParaView and for the start from the steady state (SteadySolutionFile.H)
\*---------------------------------------------------------------------------*/
#pragma once

#include "SeepageCase.H"
#include "SteadySolution.H"

#include <filesystem>

namespace seep {

void writeSteadySolution(const std::filesystem::path& dir, const SeepageCase& c, const SteadySolution& s, double rho0,
                         double g, double seconds);

} // namespace seep
