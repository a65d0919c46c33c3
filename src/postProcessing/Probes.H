// `type probes;` SPH-interpolated p and U at fixed points, in OpenFOAM's probes layout:
// postProcessing/<name>/<startTime>/p and .../U. A probe in a dry spot (see PointSample::wet)
// reports the air's gauge pressure 0 and velocity (0 0 0).
#pragma once

#include "FunctionObject.H"
#include "Interpolation.H"

#include "TimeSeriesFile.H"

namespace seep {

template<int D>
class Probes final : public FunctionObject<D>
{
public:
    explicit Probes(const FunctionObjectArgs<D>& a);
    void write(double time, const System<D>& sys, const RateEvaluator<D>& kernel) override;

private:
    std::vector<Vec<D>> points_;
    bool writeP_ = false, writeU_ = false;
    TimeSeriesFile p_, U_;
};

} // namespace seep
