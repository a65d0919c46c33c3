/*---------------------------------------------------------------------------*\
Description
    The numerical choices of system/sphSchemes.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Kernel.H"

#include <memory>

namespace seep {

class Dictionary;

enum class DiffusionType { none, molteniColagrossi, fourtakas };
// symplectic: two rate evaluations per step (SymplecticIntegrator.H); verlet: one, with an Euler
// step every verletSteps steps (VerletIntegrator.H).
enum class TimeScheme { symplectic, verlet };
// explicit: the drag is one more acceleration (time step limited by maxDragCo);
// exact: integrated per particle over each step as a decay (SymplecticIntegrator.H), no limit.
enum class DragIntegration { explicitEuler, exact };

// Particle shifting (terms/ParticleShifting.H); off with coefficient 0.
struct ShiftingSettings
{
    double coefficient = 0.0; // A of dr = -A h U dt grad C
    double surface = 0.75;    // div r / D below which a particle is at a free surface and stays
    double maxShift = 0.05;   // the largest shift of a step, in h
};

struct SchemeSettings
{
    KernelType kernel = KernelType::wendlandC6;
    double hOverDp = 1.5;
    DiffusionType diffusion = DiffusionType::fourtakas;
    double delta = 0.05; // the scheme study of docs/accuracy.md (0.1 made the seepage surface sink)
    bool laminarViscosity = true;
    double artificialAlpha = 0.0; // Monaghan alpha; 0 switches the term off
    TimeScheme timeScheme =
        TimeScheme::verlet; // docs/accuracy.md: the symplectic scheme's errors at 0.4-0.55 of its CPU
    int verletSteps = 40;   // DualSPHysics' VerletSteps
    DragIntegration drag = DragIntegration::exact; // Verlet takes no other with a soil
    ShiftingSettings shifting;
    // system/sphSchemes as read, for the pair terms that read entries of their own (terms/Term.H);
    // null where a case is built without one (tests, benchmarks)
    std::shared_ptr<const Dictionary> dictionary;
};

} // namespace seep
