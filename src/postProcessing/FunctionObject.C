#include "FunctionObject.H"

#include "FlowRate.H"
#include "FreeSurface.H"
#include "Probes.H"
#include "ReferenceError.H"
#include "SectionFlow.H"

#include <algorithm>
#include <limits>
#include <sstream>

namespace seep {

namespace {

// The box around every particle at the start (water, buffers, walls, soil), widened by the kernel
// support (a sample sees the particles within it): where a sample can ever find water, but for
// water rising above it in a case without a lid.
struct CaseExtent
{
    double x0 = std::numeric_limits<double>::max(), x1 = -std::numeric_limits<double>::max();
    double y0 = std::numeric_limits<double>::max(), y1 = -std::numeric_limits<double>::max();

    void add(const Vec<2>& x)
    {
        x0 = std::min(x0, x[0]), x1 = std::max(x1, x[0]);
        y0 = std::min(y0, x[1]), y1 = std::max(y1, x[1]);
    }
    std::string shown() const
    {
        std::ostringstream s;
        s << "x from " << x0 << " to " << x1 << ", y from " << y0 << " to " << y1;
        return s.str();
    }
};

CaseExtent extentOf(const System<2>& sys, double support)
{
    CaseExtent e;
    for (const auto& x : sys.fluid.x) e.add(x);
    for (const auto& x : sys.wall.x) e.add(x);
    for (const auto& x : sys.soil.x) e.add(x);
    e.x0 -= support, e.x1 += support, e.y0 -= support, e.y1 += support;
    return e;
}

// A sample point beside or below every particle can never see water: an error. One above them
// all sees water only if it rises there: a warning.
void checkInside(const Dictionary& d, const std::string& keyword, const std::string& what, double x, double y,
                 bool checkY, const CaseExtent& e)
{
    std::ostringstream m;
    m << what << " lies ";
    if (x < e.x0 || x > e.x1 || (checkY && y < e.y0))
    {
        m << "outside the case's particles (" << e.shown() << "): it would never sample water";
        d.fail(keyword, m.str());
    }
    if (checkY && y > e.y1)
    {
        m << "above every particle of the case (" << e.shown() << "): it samples water only if the water rises there";
        d.warn(keyword, m.str());
    }
}

void checkSamplesInside(const std::string& type, const Dictionary& d, const CaseExtent& e)
{
    if (e.x0 > e.x1) return; // no particles
    if (type == "probes")
    {
        const auto points = d.getVectorList("probeLocations", 3);
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            std::ostringstream what;
            what << "probe " << i << " at (" << points[i][0] << ' ' << points[i][1] << ' ' << points[i][2] << ")";
            checkInside(d, "probeLocations", what.str(), points[i][0], points[i][1], true, e);
        }
    }
    else if (type == "sectionFlow")
    {
        for (double x : d.getScalarList("sections"))
        {
            std::ostringstream what;
            what << "section x = " << x;
            checkInside(d, "sections", what.str(), x, 0.0, false, e);
        }
    }
    else if (type == "freeSurface" && d.found("xRange"))
    {
        const auto r = d.getNumbers("xRange", 2);
        const double a = std::max(r[0], e.x0), b = std::min(r[1], e.x1);
        std::ostringstream what;
        what << "xRange (" << r[0] << ' ' << r[1] << ")";
        if (!(a < b)) checkInside(d, "xRange", what.str(), r[0] < e.x0 ? r[0] : r[1], 0.0, false, e);
    }
}

} // namespace

std::vector<std::unique_ptr<FunctionObject<2>>>
makeFunctionObjects(const Dictionary& functions, const std::filesystem::path& caseDir, double startTime,
                    double defaultInterval, int timePrecision, const System<2>& sys)
{
    std::vector<std::unique_ptr<FunctionObject<2>>> out;
    const std::string start = timeName(startTime, timePrecision);
    const CaseExtent extent = extentOf(sys, 2.0 * sys.h);
    for (const Entry& e : functions.entries())
    {
        if (!e.isDict()) functions.fail(e.keyword, "each function object is a sub-dictionary: " + e.keyword + " { type ...; }");
        const Dictionary& d = *e.dict;
        const std::string type = d.getWord("type", {"probes", "freeSurface", "flowRate", "sectionFlow", "referenceError"});
        d.getWordOrDefault("writeControl", {"adjustableRunTime", "runTime"}, "adjustableRunTime");
        const double interval = d.getOrDefault<double>("writeInterval", defaultInterval);
        if (!(interval > 0.0)) d.fail("writeInterval", "writeInterval must be positive");
        const auto dir = caseDir / "postProcessing" / e.keyword;
        if (type == "probes")
            out.push_back(std::make_unique<Probes<2>>(e.keyword, d, dir / start, interval, startTime));
        else if (type == "freeSurface")
            out.push_back(std::make_unique<FreeSurface<2>>(e.keyword, d, dir, interval, startTime, timePrecision, sys));
        else if (type == "sectionFlow")
            out.push_back(std::make_unique<SectionFlow<2>>(e.keyword, d, dir / start, interval, startTime, sys));
        else if (type == "referenceError")
            out.push_back(std::make_unique<ReferenceError<2>>(e.keyword, d, caseDir, dir / start, interval, startTime, sys));
        else
        {
            d.checkKeywords({"type", "writeInterval", "writeControl"});
            out.push_back(std::make_unique<FlowRate<2>>(e.keyword, dir / start, interval, startTime, sys));
        }
        checkSamplesInside(type, d, extent);
    }
    return out;
}

} // namespace seep
