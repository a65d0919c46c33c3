/*---------------------------------------------------------------------------*\
Description
    What seepPotentialFoam writes to postProcessing/seepPotentialFoam/ (case coordinates):
      freeSurface.xy  the free surface, `#  x  y` columns like the freeSurface function object's
                      (finiteElement: each piece of the p = 0 contour, blank lines between them)
      seepage.dat     discharge, flows through each reservoir, drain and the seepage faces, exit
                      point, method, grid or mesh, iterations, time (key value)
      head.vti        trialSurface, Baiocchi: the grid, for ParaView and for the start from the
                      steady state (SteadySolutionFile.H)
      head.vtu        finiteElement: the mesh, with the total head h, pressure head, pressure,
                      stream function (its contours and those of h are the flow net) and the
                      node's condition at the nodes, the Darcy velocity, zone and saturated
                      fraction in the triangles (MeshSolutionFile.H)
      flowNet.dat     finiteElement: h and the stream function on a grid over the soil, for
                      gnuplot's contours (etc/RunFunctions: plotFlowNet)
      boundary.xy     finiteElement: the meshed soil's outline
\*---------------------------------------------------------------------------*/
#pragma once

#include "SeepageCase.H"
#include "SteadySolution.H"

#include <filesystem>

namespace seep {

void writeSteadySolution(const std::filesystem::path& dir, const SeepageCase& c, const SteadySolution& s, double rho0,
                         double g, double seconds);

void writeFiniteElementSolution(const std::filesystem::path& dir, const SeepageCase& c, const FiniteElementSolution& s,
                                double seconds);

} // namespace seep
