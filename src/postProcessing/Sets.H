/*---------------------------------------------------------------------------*\
Description
    `type sets;` p, h and U sampled along lines, in OpenFOAM's sets layout: at each write time
    postProcessing/<name>/<time>/<set>_<scalar fields>.xy (the coordinate, then one column a
    scalar field, in the order of `fields`) and <set>_U.xy (the coordinate, then Ux Uy Uz), and
    with p among the fields, the force of the pressure on each set per unit width, F = integral
    of p ds along it (trapezoidal, N/m: the uplift on a structure's base when the set runs along
    it), as a time series postProcessing/<name>/<startTime>/force. What is sampled is the probes'
    (Probes.H): a dry point reads p 0, U (0 0 0) and h nan. `axis` is the coordinate written
    first: distance along the line (default), x, y, or xyz (three columns).

    The engineer's lines: the uplift pressure along a base (the set at the base's face), the head
    on a vertical (the exit gradient at the downstream ground is its slope there), the pressure
    along a slope or a sheet pile's face.

Usage
    lines
    {
        type            sets;
        fields          (p h U);
        axis            distance;
        writeInterval   10;
        sets
        {
            base   { type uniform; start (-1 0 0); end (1 0 0); nPoints 41; }
            toe    { type uniform; start (3 -2 0); end (3 0 0); nPoints 21; }
        }
    }
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObject.H"

#include "TimeSeriesFile.H"

#include <string>
#include <vector>

namespace seep {

template<int D>
class Sets final : public FunctionObject<D>
{
public:
    explicit Sets(const FunctionObjectArgs<D>& a);
    void write(double time, const System<D>& sys, const RateEvaluator<D>& kernel) override;

    struct Line
    {
        std::string name;
        Vec<D> start, end;
        std::vector<Vec<D>> points;
    };

private:
    std::vector<Line> lines_;
    std::vector<std::string> scalars_; // p and h, in the order of `fields`
    bool writeU_ = false;
    std::string axis_;
    std::filesystem::path dir_;
    int timePrecision_;
    TimeSeriesFile force_;
};

} // namespace seep
