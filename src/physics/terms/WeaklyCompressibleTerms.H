/*---------------------------------------------------------------------------*\
Description
    The pair terms of the weakly-compressible scheme, paper eqs. (13) and (15), in the order the
    fused pass adds them (rates/FluidForces.H). Gravity, the soil's drag (soil/SoilCoupling.H)
    and the wall limiter of continuity are not pair terms.

    A new pair term: its header in terms/ (Term.H says what it declares) and its line here.
\*---------------------------------------------------------------------------*/
#pragma once

#include "ArtificialViscosity.H"
#include "Continuity.H"
#include "DensityDiffusion.H"
#include "LaminarViscosity.H"
#include "ParticleShifting.H"
#include "PressureGradient.H"

#include <tuple>

namespace seep {

using WeaklyCompressibleTerms =
    std::tuple<Continuity, DensityDiffusion, PressureGradient, LaminarViscosity, ArtificialViscosity, ParticleShifting>;

} // namespace seep
