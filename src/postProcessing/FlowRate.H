/*---------------------------------------------------------------------------*\
Description
    `type flowRate;` discharge per unit width [m2/s] through the inlet and outlet planes and into
    the drains, from the particle volumes that crossed them since the previous write divided by
    the time between the writes: postProcessing/<name>/<startTime>/flowRate.dat, columns
    `# Time inflow outflow` (all inlets; all outlets and drains), then one column for each inlet,
    outlet and drain by its block's name, in its direction of flow (into the domain at an inlet,
    out of it at an outlet or a drain).

Usage
    flowRate { type flowRate; writeInterval 1; }
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObject.H"

#include "TimeSeriesFile.H"

#include <vector>

namespace seep {

template<int D>
class FlowRate final : public FunctionObject<D>
{
public:
    explicit FlowRate(const FunctionObjectArgs<D>& a);
    void write(double time, const System<D>& sys, const RateEvaluator<D>& kernel) override;

private:
    double lastTime_, lastIn_, lastOut_;
    std::vector<double> lastThrough_; // of each condition of sys.conditions
    TimeSeriesFile out_;
};

} // namespace seep
