#include "FunctionObject.H"

#include "FieldFile.H"

#include <algorithm>
#include <limits>
#include <sstream>

namespace seep {

SampleExtent::SampleExtent(const System<2>& sys, double support)
    : x0(std::numeric_limits<double>::max()), x1(-std::numeric_limits<double>::max()),
      y0(std::numeric_limits<double>::max()), y1(-std::numeric_limits<double>::max())
{
    const auto add = [&](const Vec<2>& x) {
        x0 = std::min(x0, x[0]), x1 = std::max(x1, x[0]);
        y0 = std::min(y0, x[1]), y1 = std::max(y1, x[1]);
    };
    for (const auto& x : sys.fluid.x) add(x);
    for (const auto& x : sys.wall.x) add(x);
    for (const auto& x : sys.soil.x) add(x);
    if (empty()) return;
    x0 -= support, x1 += support, y0 -= support, y1 += support;
}

std::string SampleExtent::shown() const
{
    std::ostringstream s;
    s << "x from " << x0 << " to " << x1 << ", y from " << y0 << " to " << y1;
    return s.str();
}

void SampleExtent::check(const Dictionary& d, const std::string& keyword, const std::string& what, double x, double y,
                         bool checkY) const
{
    if (empty()) return; // no particles
    std::ostringstream m;
    m << what << " lies ";
    if (x < x0 || x > x1 || (checkY && y < y0))
    {
        m << "outside the case's particles (" << shown() << "): it would never sample water";
        d.fail(keyword, m.str());
    }
    if (checkY && y > y1)
    {
        m << "above every particle of the case (" << shown() << "): it samples water only if the water rises there";
        d.warn(keyword, m.str());
    }
}

std::vector<std::unique_ptr<FunctionObject<2>>> makeFunctionObjects(const Dictionary& functions,
                                                                    const std::filesystem::path& caseDir,
                                                                    double startTime, double defaultInterval,
                                                                    int timePrecision, const System<2>& sys)
{
    std::vector<std::unique_ptr<FunctionObject<2>>> out;
    const std::string start = timeName(startTime, timePrecision);
    const SampleExtent extent(sys, 2.0 * sys.h);
    for (const Entry& e : functions.entries())
    {
        if (!e.isDict())
            functions.fail(e.keyword, "each function object is a sub-dictionary: " + e.keyword + " { type ...; }");
        const Dictionary& d = *e.dict;
        const auto& make = FunctionObjectTable::select(d, "type");
        d.getWordOrDefault("writeControl", {"adjustableRunTime", "runTime"}, "adjustableRunTime");
        const double interval = d.getOrDefault<double>("writeInterval", defaultInterval);
        if (!(interval > 0.0)) d.fail("writeInterval", "writeInterval must be positive");
        const auto dir = caseDir / "postProcessing" / e.keyword;
        out.push_back(make({e.keyword, d, caseDir, dir, dir / start, interval, startTime, timePrecision, sys, extent}));
    }
    return out;
}

} // namespace seep
