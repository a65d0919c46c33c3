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
        line << "# discharge per unit width [m2/s] through the inlet and outlet planes,\n"
             << "# averaged over the interval that ends at Time\n"
             << "# Time inflow outflow\n";
    }
    const double qIn = (sys.counters.volumeIn - lastIn_) / dt;
    const double qOut = (sys.counters.volumeOut - lastOut_) / dt;
    line << std::setprecision(8) << time << ' ' << qIn << ' ' << qOut << '\n';
    out_.append(line.str());
    lastTime_ = time;
    lastIn_ = sys.counters.volumeIn;
    lastOut_ = sys.counters.volumeOut;
}

} // namespace seep
