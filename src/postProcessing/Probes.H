/*---------------------------------------------------------------------------*\
Description
    `type probes;` SPH-interpolated p and U, and the total head h = y + p/(rho0 g), at fixed
    points, in OpenFOAM's probes layout: postProcessing/<name>/<startTime>/p, .../U and .../h
    (docs/model.md section 7). A probe in a dry spot (PointSample::wet) reports the air's gauge
    pressure 0, velocity (0 0 0) and head nan (there is no water to have one). Probes beside
    or below every particle are refused before the run, probes above them all are warned of.

Usage
    gauges
    {
        type            probes;
        fields          (p U h);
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
    bool writeP_ = false, writeU_ = false, writeH_ = false;
    TimeSeriesFile p_, U_, h_;
};

} // namespace seep
