#include "SectionFlow.H"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace seep {

template<>
SectionFlow<2>::SectionFlow(const FunctionObjectArgs<2>& a)
    : FunctionObject<2>(a), out_(a.seriesDir / "sectionFlow.dat")
{
    const Dictionary& d = a.dict;
    d.checkKeywords({"type", "writeInterval", "writeControl", "sections"});
    xs_ = d.getScalarList("sections");
    if (xs_.empty()) d.fail("sections", "give at least one section: sections (x1 x2 ...);");
    for (double x : xs_)
    {
        std::ostringstream what;
        what << "section x = " << x;
        a.extent.check(d, "sections", what.str(), x, 0.0, false);
    }
}

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(FunctionObjectTable, sectionFlow, makeFunctionObject<SectionFlow<2>>)

template<>
double SectionFlow<2>::discharge(const System<2>& sys, double x)
{
    const auto& f = sys.fluid;
    const double h = sys.h;
    double q = 0.0;
    for (std::size_t j = 0; j < f.size(); ++j)
    {
        if (f.kind[j] != Kind::fluid) continue;
        const double r = std::abs(f.x[j][0] - x) / h;
        if (r >= 2.0) continue;
        const double t = 0.5 * r, a = 1.0 - t; // 1-D Wendland C4: (3 / 4h) (1 - t)^5 (1 + 5t + 8t^2)
        q += f.mass[j] / f.rho[j] * f.v[j][0] * 0.75 / h * a * a * a * a * a * (1.0 + 5.0 * t + 8.0 * t * t);
    }
    return q;
}

template<>
void SectionFlow<2>::write(double time, const System<2>& sys, const RateEvaluator<2>&)
{
    std::ostringstream line;
    if (!out_.started())
    {
        line << "# discharge per unit width [m2/s] through the vertical lines x = const\n# Time";
        for (double x : xs_) line << " q(x=" << x << ')';
        line << '\n';
    }
    line << std::setprecision(8) << time;
    for (double x : xs_) line << ' ' << discharge(sys, x);
    line << '\n';
    out_.append(line.str());
}

} // namespace seep
