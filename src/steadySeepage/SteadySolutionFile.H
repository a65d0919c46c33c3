/*---------------------------------------------------------------------------*\
Description
    head.vti: a steady solution as VTK image data, for ParaView and for seepSphFoam's start from the
    steady state. Point arrays h (head in case coordinates), psi (pressure head), p (rho0 g psi),
    U (Darcy velocity); field data surfaceX, surfaceY (the free surface, block coordinates) and
    exitHeight. The origin is the soil block's upstream bottom corner (x0, y0).
\*---------------------------------------------------------------------------*/
#pragma once

#include "SteadySolution.H"

#include <filesystem>

namespace seep {

void writeSteadySolutionFile(const std::filesystem::path& file, const SteadySolution& s, double x0, double y0,
                             double rho0, double g);

struct SteadySolutionFile
{
    SteadySolution solution; // grid, pressureHead, qx, qy, surface, exit point
    double x0 = 0, y0 = 0;
};

// Throws std::runtime_error naming the file when it is missing or lacks an array.
SteadySolutionFile readSteadySolutionFile(const std::filesystem::path& file);

} // namespace seep
