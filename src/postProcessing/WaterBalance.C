/*---------------------------------------------------------------------------*\
Description
    `type waterBalance;` the water balance of the domain: the volume of water in it (the water
    particles' m/rho0, buffers excluded; per unit width in 2-D), the volumes that came in through
    the inlets and went out through the outlets and drains since the run started here, and what neither
    explains:

        imbalance = (V - V0) - (inflow - outflow)

    Every particle crossing an inlet or outlet plane carries its own m/rho0 into or out of both
    V and the counters, so the imbalance is zero to rounding unless water left in another way:
    beyond a given `domain` box (counted lost) or removed inside a wall (the log's final counts
    say which). A drawdown or a filling is read off V against time.

    Written to postProcessing/<name>/<startTime>/waterBalance.dat, columns
    `# Time volume inflow outflow imbalance` [m2 in 2-D].

Usage
    functions
    {
        balance { type waterBalance; writeInterval 1; }
    }
\*---------------------------------------------------------------------------*/
#include "FunctionObject.H"
#include "TimeSeriesFile.H"

#include <iomanip>
#include <sstream>

namespace seep {

namespace {

class WaterBalance final : public FunctionObject<2>
{
public:
    explicit WaterBalance(const FunctionObjectArgs<2>& a)
        : FunctionObject<2>(a), volume0_(volume(a.sys)), in0_(a.sys.counters.volumeIn), out0_(a.sys.counters.volumeOut),
          out_(a.seriesDir / "waterBalance.dat")
    {
        a.dict.checkKeywords({"type", "writeInterval", "writeControl"});
    }

    void write(double time, const System<2>& sys, const RateEvaluator<2>&) override
    {
        std::ostringstream line;
        if (!out_.started())
            line << "# water in the domain (buffers excluded) and through the inlets and outlets since the start,\n"
                 << "# volumes m/rho0 [m2 per unit width]; imbalance = (volume - volume at the start) - (inflow - "
                    "outflow)\n"
                 << "# Time volume inflow outflow imbalance\n";
        const double V = volume(sys);
        const double in = sys.counters.volumeIn - in0_, out = sys.counters.volumeOut - out0_;
        line << std::setprecision(10) << time << ' ' << V << ' ' << in << ' ' << out << ' '
             << (V - volume0_) - (in - out) << '\n';
        out_.append(line.str());
    }

    static double volume(const System<2>& sys)
    {
        const auto& f = sys.fluid;
        double V = 0.0;
        for (std::size_t i = 0; i < f.size(); ++i)
            if (f.kind[i] == Kind::fluid) V += f.mass[i];
        return V / sys.constants.eos.rho0;
    }

private:
    double volume0_, in0_, out0_;
    TimeSeriesFile out_;
};

} // namespace

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(FunctionObjectTable, waterBalance, makeFunctionObject<WaterBalance>)

} // namespace seep
