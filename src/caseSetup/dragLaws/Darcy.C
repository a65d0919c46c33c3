/*---------------------------------------------------------------------------*\
Description
    `dragLaw Darcy;` the linear law: mu/k, no inertial term (beta = 0), for a zone given its
    permeability k, its hydraulic conductivity K or its D50 (docs/model.md section 2).
\*---------------------------------------------------------------------------*/
#include "DragLawTable.H"

#include <memory>

namespace seep {

namespace {

class Darcy final : public DragLaw
{
public:
    DragCoefficients coefficients(double k, double, double mu) const override { return {mu / k, 0.0}; }
};

} // namespace

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(DragLawTable, Darcy, [](const Dictionary&) { return std::make_unique<Darcy>(); })

} // namespace seep
