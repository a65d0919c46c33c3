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
    The same through any segment from a to b (a sloped section, a dam's base, a line through a
    core), to the right going from a to b (a segment drawn upwards counts flow in +x): for a
    segment steeper than 45 degrees, q = integral over y of (u_x - u_y dx/dy) dy, the particles
    weighted by their horizontal distance from it; for a flatter one, q = integral over x of
    (u_x dy/dx - u_y) dx, weighted by their vertical distance. The band's ends are level (plumb),
    so that a section from a horizontal base to above the free surface loses nothing at them.
    Written to postProcessing/<name>/<startTime>/sectionFlow.dat, columns
    `# Time q(x=x1) ... q(ax,ay)-(bx,by) ...`.

Usage
    sectionFlow { type sectionFlow; sections (1 2.5 4); writeInterval 0.5; }
    throughCore { type sectionFlow; lines (((20 0) (22 10)) ((30 0) (30 8))); writeInterval 0.5; }
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObject.H"

#include "TimeSeriesFile.H"

#include <array>
#include <vector>

namespace seep {

template<int D>
class SectionFlow final : public FunctionObject<D>
{
public:
    explicit SectionFlow(const FunctionObjectArgs<D>& a);
    void write(double time, const System<D>& sys, const RateEvaluator<D>& kernel) override;

    struct Line
    {
        std::array<double, 2> a, b;
    };
    static double discharge(const System<D>& sys, double x);
    static double discharge(const System<D>& sys, const Line& line);

private:
    std::vector<double> xs_;
    std::vector<Line> lines_;
    TimeSeriesFile out_;
};

} // namespace seep
