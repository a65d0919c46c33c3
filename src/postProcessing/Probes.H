/*---------------------------------------------------------------------------*\
Description
    `type probes;` SPH-interpolated p and U at fixed points, in OpenFOAM's probes layout:
    postProcessing/<name>/<startTime>/p and .../U (docs/model.md section 6). A probe in a dry
    spot (PointSample::wet) reports the air's gauge pressure 0 and velocity (0 0 0). Probes beside
    or below every particle are refused before the run, probes above them all are warned of.

Usage
    gauges
    {
        type            probes;
        fields          (p U);
        probeLocations  ((2.5 1 0) (2.5 5 0));
        writeInterval   0.5;
    }
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObject.H"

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
