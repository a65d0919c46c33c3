/*---------------------------------------------------------------------------*\
Description
    `type sectionFlow;` discharge per unit width [m2/s] through vertical lines x = x_i, from the
    water particles near each line:

        q(x_i) = sum_j V_j u_x,j w(x_j - x_i),   V_j = m_j / rho_j,

    with w the 1-D Wendland C4 weight of support 2h (integral 1). Each particle stands for its
    volume of free water moving at the Darcy velocity (docs/model.md section 1), so the sum is the
    flux through the line averaged over a band about 2h wide, whatever the walls and the free
    surface do; on a lattice of spacing h/1.5 the weights sum to 1 within 0.09 % (C2: 0.3 %).
    Smooth in time, unlike counting crossing particles; unlike a line integral of the interpolated
    velocity, not pulled down by the walls' zero velocity near the base (docs/accuracy.md).
    Written to postProcessing/<name>/<startTime>/sectionFlow.dat, columns `# Time q(x=x1) ...`.

Usage
    sectionFlow { type sectionFlow; sections (1 2.5 4); writeInterval 0.5; }
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObject.H"

#include "TimeSeriesFile.H"

namespace seep {

template<int D>
class SectionFlow final : public FunctionObject<D>
{
public:
    explicit SectionFlow(const FunctionObjectArgs<D>& a);
    void write(double time, const System<D>& sys, const RateEvaluator<D>& kernel) override;

    static double discharge(const System<D>& sys, double x);

private:
    std::vector<double> xs_;
    TimeSeriesFile out_;
};

} // namespace seep
