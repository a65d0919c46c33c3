#include "FlowRate.H"

#include <iomanip>
#include <sstream>

namespace seep {

template<>
FlowRate<2>::FlowRate(const FunctionObjectArgs<2>& a)
    : FunctionObject<2>(a), lastTime_(a.startTime), lastIn_(a.sys.counters.volumeIn),
      lastOut_(a.sys.counters.volumeOut), out_(a.seriesDir / "flowRate.dat")
{
    a.dict.checkKeywords({"type", "writeInterval", "writeControl"});
    for (const auto& c : a.sys.conditions) lastThrough_.push_back(c->volumeThrough());
}

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(FunctionObjectTable, flowRate, makeFunctionObject<FlowRate<2>>)

template<>
void FlowRate<2>::write(double time, const System<2>& sys, const RateEvaluator<2>&)
{
    const double dt = time - lastTime_;
    if (!(dt > 0.0)) return;
    std::ostringstream line;
    if (!out_.started())
    {
        line << "# discharge per unit width [m2/s] through the inlet and outlet planes and into the drains,\n"
             << "# averaged over the interval that ends at Time; then each boundary's own, into the domain at an\n"
             << "# inlet, out of it at an outlet or a drain\n"
             << "# Time inflow outflow";
        for (const auto& c : sys.conditions) line << ' ' << c->name();
        line << '\n';
    }
    const double qIn = (sys.counters.volumeIn - lastIn_) / dt;
    const double qOut = (sys.counters.volumeOut - lastOut_) / dt;
    line << std::setprecision(8) << time << ' ' << qIn << ' ' << qOut;
    for (std::size_t k = 0; k < sys.conditions.size(); ++k)
    {
        const double v = sys.conditions[k]->volumeThrough();
        line << ' ' << (v - lastThrough_[k]) / dt;
        lastThrough_[k] = v;
    }
    line << '\n';
    out_.append(line.str());
    lastTime_ = time;
    lastIn_ = sys.counters.volumeIn;
    lastOut_ = sys.counters.volumeOut;
}

} // namespace seep
