/*---------------------------------------------------------------------------*\
Description
    Between the stored particle table (a time directory) and the solver's particle sets.
\*---------------------------------------------------------------------------*/
#pragma once

#include "CaseSettings.H"
#include "ParticleBlocks.H"
#include "ParticleTable.H"
#include "System.H"

namespace seep {

// Sorts the table's particles into fluid, wall and soil sets, attaches the soil zones' drag
// coefficients (so that editing porousProperties needs no new particles), the open boundaries
// and the domain box. `tableDir` names the table's directory in error messages. The table is
// consumed column by column (each freed once used), so that it and the sets never both exist whole.
System<2> buildSystem(ParticleTable&& table, const CaseSettings& settings, const ParticleBlocks& blocks,
                      const std::string& tableDir);

// All particles of the system as the rows of a time directory, read in place (valid while `sys`
// lives and keeps its particles); soil zones are labelled by their index in `zoneNames` (the
// zones of constant/porousProperties).
ParticleColumns columnsOf(const System<2>& sys, const std::vector<std::string>& zoneNames);

// The same rows with the water at the start of the last step (x0, v0, rho0; p from the equation
// of state): the last good state when a step has just diverged. No old-time fields.
ParticleColumns stepStartColumnsOf(const System<2>& sys, const std::vector<std::string>& zoneNames);

} // namespace seep
