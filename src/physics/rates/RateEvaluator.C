#include "RateEvaluator.H"

namespace seep {

template std::unique_ptr<RateEvaluator<2>> makeRateEvaluator<2>(const SchemeSettings&, const System<2>&);

} // namespace seep
