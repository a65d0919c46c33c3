#include "FlowRate.H"

#include <iomanip>

namespace seep {

template<>
FlowRate<2>::FlowRate(const std::string& name, const std::filesystem::path& dir, double interval,
                      double startTime, const System<2>& sys)
    : FunctionObject<2>(name, interval, startTime), lastTime_(startTime), lastIn_(sys.counters.volumeIn),
      lastOut_(sys.counters.volumeOut), dir_(dir)
{}

template<>
void FlowRate<2>::write(double time, const System<2>& sys, const RateEvaluator<2>&)
{
    const double dt = time - lastTime_;
    if (!(dt > 0.0)) return;
    if (!out_.is_open()) // opened at the first write: a bad input writes nothing
    {
        std::filesystem::create_directories(dir_);
        out_.open(dir_ / "flowRate.dat");
        out_ << "# discharge per unit width [m2/s] through the inlet and outlet planes,\n"
             << "# averaged over the interval that ends at Time\n"
             << "# Time inflow outflow\n";
    }
    const double qIn = (sys.counters.volumeIn - lastIn_) / dt;
    const double qOut = (sys.counters.volumeOut - lastOut_) / dt;
    out_ << std::setprecision(8) << time << ' ' << qIn << ' ' << qOut << std::endl;
    lastTime_ = time;
    lastIn_ = sys.counters.volumeIn;
    lastOut_ = sys.counters.volumeOut;
}

} // namespace seep
