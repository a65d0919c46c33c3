/*---------------------------------------------------------------------------*\
Description
    `type freeSurface;` the water surface line y(x), written to
    postProcessing/<name>/<time>/freeSurface.xy. In each column x the surface is the highest y
    where the water's Shepard sum sum_b V_b W(x - x_b) equals `threshold` (0.5: half the kernel is
    water), bracketed on a vertical scan of step dp/4 and refined with Brent's method (GSL).
    Columns without water are left out.

Usage
    surface
    {
        type            freeSurface;
        xRange          (0 5);      // default: the domain
        spacing         0.05;       // between columns, default dp
        threshold       0.5;
        writeInterval   1;
    }
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObject.H"

namespace seep {

template<int D>
class FreeSurface final : public FunctionObject<D>
{
public:
    explicit FreeSurface(const FunctionObjectArgs<D>& a);
    void write(double time, const System<D>& sys, const RateEvaluator<D>& kernel) override;

    // The surface heights at the columns (NaN where a column is dry); public for tests.
    static std::vector<double> surfaceHeights(const System<D>& sys, const RateEvaluator<D>& kernel,
                                              const std::vector<double>& xs, double yMin, double yMax,
                                              double threshold);

private:
    std::filesystem::path dir_;
    std::vector<double> xs_;
    double yMin_, yMax_, threshold_;
    int timePrecision_;
};

} // namespace seep
