/*---------------------------------------------------------------------------*\
Description
    `type flowRate;` discharge per unit width [m2/s] through the inlet and outlet planes, from the
    particle volumes that crossed them since the previous write divided by the time between the
    writes: postProcessing/<name>/<startTime>/flowRate.dat, columns `# Time inflow outflow`.

Usage
    flowRate { type flowRate; writeInterval 1; }
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObject.H"

#include "TimeSeriesFile.H"

namespace seep {

template<int D>
class FlowRate final : public FunctionObject<D>
{
public:
    explicit FlowRate(const FunctionObjectArgs<D>& a);
    void write(double time, const System<D>& sys, const RateEvaluator<D>& kernel) override;

private:
    double lastTime_, lastIn_, lastOut_;
    TimeSeriesFile out_;
};

} // namespace seep
