#include "SectionFlow.H"

#include "Interpolation.H"

#include <iomanip>

namespace seep {

template<>
SectionFlow<2>::SectionFlow(const std::string& name, const Dictionary& d, const std::filesystem::path& dir,
                            double interval, double startTime, const System<2>&)
    : FunctionObject<2>(name, interval, startTime), dir_(dir)
{
    d.checkKeywords({"type", "writeInterval", "writeControl", "sections"});
    xs_ = d.getScalarList("sections");
    if (xs_.empty()) d.fail("sections", "give at least one section: sections (x1 x2 ...);");
}

template<>
double SectionFlow<2>::discharge(const System<2>& sys, const RateEvaluator<2>& kernel, double x)
{
    const double dy = 0.25 * sys.dp;
    double q = 0.0, previous = 0.0;
    for (double y = sys.domainMin[1]; y <= sys.domainMax[1]; y += dy)
    {
        const PointSample<2> s = samplePoint(sys, kernel, Vec<2>(x, y));
        const double u = s.wet() ? s.U[0] : 0.0;
        q += 0.5 * (u + previous) * dy;
        previous = u;
    }
    return q;
}

template<>
void SectionFlow<2>::write(double time, const System<2>& sys, const RateEvaluator<2>& kernel)
{
    if (!out_.is_open()) // opened at the first write: a bad input writes nothing
    {
        std::filesystem::create_directories(dir_);
        out_.open(dir_ / "sectionFlow.dat");
        out_ << "# discharge per unit width [m2/s] through the vertical lines x = const\n# Time";
        for (double x : xs_) out_ << " q(x=" << x << ')';
        out_ << '\n';
    }
    out_ << std::setprecision(8) << time;
    for (double x : xs_) out_ << ' ' << discharge(sys, kernel, x);
    out_ << std::endl;
}

} // namespace seep
