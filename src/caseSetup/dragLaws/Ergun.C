/*---------------------------------------------------------------------------*\
Description
    `dragLaw Ergun;` Ergun's law (paper eq. 7, corrected, docs/model.md section 2): the linear
    coefficient mu/k and the inertial one beta = 1.75 / (sqrt(150 k) phi^(3/2)).
\*---------------------------------------------------------------------------*/
#include "DragLawTable.H"

#include <memory>

namespace seep {

namespace {

class Ergun final : public DragLaw
{
public:
    DragCoefficients coefficients(double k, double porosity, double mu) const override
    {
        return {mu / k, ergunBeta(k, porosity)};
    }
};

} // namespace

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(DragLawTable, Ergun, [](const Dictionary&) { return std::make_unique<Ergun>(); })

} // namespace seep
