/*---------------------------------------------------------------------------*\
Description
    The drag laws a soil zone of constant/porousProperties may name in `dragLaw`, each
    registered in its own file of this folder; built from the zone's dictionary (a law with
    coefficients of its own reads them there and checks them).

See also
    soil/DragLaw.H, dragLaws/Darcy.C, dragLaws/Ergun.C
\*---------------------------------------------------------------------------*/
#pragma once

#include "DragLaw.H"
#include "RunTimeSelectionTable.H"

namespace seep {

using DragLawTable = RunTimeSelectionTable<DragLaw, const Dictionary&>;

} // namespace seep
