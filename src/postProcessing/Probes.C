#include "Probes.H"

#include "Interpolation.H"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace seep {

namespace {

// OpenFOAM's probes layout: columns left-aligned, width precision + 7 (docs/model.md 7)
constexpr int precision = 6;
constexpr int width = precision + 7;

void header(std::ostream& out, const std::vector<Vec<2>>& points)
{
    for (std::size_t i = 0; i < points.size(); ++i)
        out << "# Probe " << i << " (" << points[i][0] << ' ' << points[i][1] << " 0)\n";
    out << std::left << std::setw(width) << "# Time";
    for (std::size_t i = 0; i < points.size(); ++i) out << std::setw(width) << i;
    out << '\n';
}

} // namespace

template<>
Probes<2>::Probes(const FunctionObjectArgs<2>& a)
    : FunctionObject<2>(a), p_(a.seriesDir / "p"), U_(a.seriesDir / "U"), h_(a.seriesDir / "h")
{
    const Dictionary& d = a.dict;
    d.checkKeywords({"type", "fields", "probeLocations", "writeInterval", "writeControl"});
    for (const Token& t : d.entry("fields").tokens)
    {
        if (t.type == Token::Type::punctuation) continue;
        if (t.text == "p")
            writeP_ = true;
        else if (t.text == "U")
            writeU_ = true;
        else if (t.text == "h")
            writeH_ = true;
        else
            throw InputError(t.where.file, t.where.line,
                             "keyword 'fields': probes can sample p, U and h, not '" + t.text + "'");
    }
    const auto locations = d.getVectorList("probeLocations", 3);
    for (const auto& v : locations) points_.push_back(Vec<2>(v[0], v[1]));
    if (points_.empty()) d.fail("probeLocations", "give at least one probe location");
    for (std::size_t i = 0; i < locations.size(); ++i)
    {
        std::ostringstream what;
        what << "probe " << i << " at (" << locations[i][0] << ' ' << locations[i][1] << ' ' << locations[i][2] << ")";
        a.extent.check(d, "probeLocations", what.str(), locations[i][0], locations[i][1], true);
    }
}

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(FunctionObjectTable, probes, makeFunctionObject<Probes<2>>)

template<>
void Probes<2>::write(double time, const System<2>& sys, const RateEvaluator<2>& kernel)
{
    std::ostringstream p, U, h;
    if (writeP_ && !p_.started()) header(p, points_);
    if (writeU_ && !U_.started()) header(U, points_);
    if (writeH_ && !h_.started()) header(h, points_);
    p << std::left << std::setprecision(precision) << std::setw(width) << time;
    U << std::left << std::setprecision(precision) << std::setw(width) << time;
    h << std::left << std::setprecision(precision) << std::setw(width) << time;
    const double rho0g = sys.constants.eos.rho0 * sys.gravity();
    for (const Vec<2>& x : points_)
    {
        const PointSample<2> s = samplePoint(sys, kernel, x);
        if (writeP_) p << std::setw(width) << s.p;
        if (writeH_) h << std::setw(width) << (s.wet() ? x[1] + s.p / rho0g : std::nan(""));
        if (writeU_)
        {
            std::ostringstream u;
            u << std::setprecision(precision) << '(' << s.U[0] << ' ' << s.U[1] << " 0)";
            U << std::setw(width) << u.str() << ' ';
        }
    }
    p << '\n';
    U << '\n';
    if (writeP_) p_.append(p.str());
    if (writeU_) U_.append(U.str());
    h << '\n';
    if (writeH_) h_.append(h.str());
}

} // namespace seep
