// `type sectionFlow; sections (x1 x2 ...);` discharge per unit width [m2/s] through vertical
// lines x = x_i: q = integral of u_x dy over the wet part of the line, with u_x the SPH
// (Shepard) interpolation of the water velocity (in soil: the Darcy velocity) sampled every
// dp/4 and integrated by the trapezoidal rule. Smooth in time, unlike counting crossing
// particles, so it is the discharge to compare with a steady reference.
// Written to postProcessing/<name>/<startTime>/sectionFlow.dat, columns `# Time q(x=x1) ...`.
#pragma once

#include "FunctionObject.H"

#include <fstream>

namespace seep {

template<int D>
class SectionFlow final : public FunctionObject<D>
{
public:
    SectionFlow(const std::string& name, const Dictionary& d, const std::filesystem::path& dir,
                double interval, double startTime, const System<D>& sys);
    void write(double time, const System<D>& sys, const RateEvaluator<D>& kernel) override;

    static double discharge(const System<D>& sys, const RateEvaluator<D>& kernel, double x);

private:
    std::vector<double> xs_;
    std::filesystem::path dir_;
    std::ofstream out_;
};

} // namespace seep
