#include "FlowRate.H"

#include <iomanip>
#include <sstream>

namespace seep {

template<>
FlowRate<2>::FlowRate(const std::string& name, const std::filesystem::path& dir, double interval,
                      double startTime, const System<2>& sys)
    : FunctionObject<2>(name, interval, startTime), lastTime_(startTime), lastIn_(sys.counters.volumeIn),
      lastOut_(sys.counters.volumeOut), out_(dir / "flowRate.dat")
{}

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
