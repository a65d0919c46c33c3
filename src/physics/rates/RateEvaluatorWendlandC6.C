#include "RateEvaluator.H"

namespace seep {

template std::unique_ptr<RateEvaluator<2>> makeRateEvaluatorWith<2>(const WendlandC6<2>&, const TermContext&, bool,
                                                                    bool);

} // namespace seep
