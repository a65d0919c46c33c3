#include "BlockGeometry.H"

#include "SoilCoupling.H"

#include <algorithm>

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace seep {

std::vector<std::vector<double>> readCorners(const Dictionary& b, const std::string& key)
{
    const std::string usage = key + " takes two corners: " + key + " (xmin ymin) (xmax ymax); " + b.foundText(key);
    std::vector<Token> tokens = b.entry(key).tokens;
    if (tokens.size() > 2 && tokens.front().text == "(" && tokens[1].text == "(")
        tokens = std::vector<Token>(tokens.begin() + 1, tokens.end() - 1);
    std::vector<std::vector<double>> corners;
    std::size_t i = 0;
    while (i < tokens.size())
    {
        if (tokens[i].text != "(" || i + 3 >= tokens.size() || tokens[i + 3].text != ")" ||
            tokens[i + 1].type != Token::Type::number || tokens[i + 2].type != Token::Type::number)
            b.fail(key, usage);
        try
        {
            corners.push_back({std::stod(tokens[i + 1].text), std::stod(tokens[i + 2].text)});
        }
        catch (const std::out_of_range&) // 1e400
        {
            b.fail(key, "a corner of " + key + " is out of range for a double; " + b.foundText(key));
        }
        i += 4;
    }
    if (corners.size() != 2) b.fail(key, usage);
    return corners;
}

Box2 readBox(const Dictionary& b)
{
    const auto v = readCorners(b, "box");
    Box2 box{{v[0][0], v[0][1]}, {v[1][0], v[1][1]}};
    if (!(box.upper[0] >= box.lower[0] && box.upper[1] >= box.lower[1]))
        b.fail("box", "the second corner of box must lie above and right of the first");
    return box;
}

std::vector<double> lattice(double lo, double hi, double dp)
{
    std::vector<double> x;
    const long n = std::lround((hi - lo) / dp);
    for (long i = 0; i < n; ++i) x.push_back(lo + (double(i) + 0.5) * dp);
    return x;
}

void requireMultiple(const Dictionary& b, const char* key, double length, double dp)
{
    const double n = length / dp;
    if (std::abs(n - std::round(n)) > 1e-6 * std::max(1.0, n))
        b.fail(key, "the block's size (" + std::to_string(length) + ") is not a whole number of dp (" +
                        std::to_string(dp) + ")");
}

void requireMultiples(const Dictionary& b, const Box2& box, double dp)
{
    requireMultiple(b, "box", box.upper[0] - box.lower[0], dp);
    requireMultiple(b, "box", box.upper[1] - box.lower[1], dp);
}

double thinnest(const Box2& box) { return std::min(box.upper[0] - box.lower[0], box.upper[1] - box.lower[1]); }

void warnIfUnresolved(const Dictionary& b, const std::string& name, const std::string& what, double thickness,
                      double dp, int support)
{
    const long layers = std::lround(thickness / dp);
    if (layers >= support) return;
    std::ostringstream m;
    m << "block '" << name << "': " << what << " is " << layers << " dp thick, fewer than the " << support
      << " dp of the kernel support (2h): dp = " << dp << " m does not resolve it; dp <= " << thickness / support
      << " m would";
    b.warn("box", m.str());
}

void hydrostatic(const CaseSettings& s, double level, double y, double& p, double& rho)
{
    const auto& eos = s.constants.eos;
    p = eos.rho0 * s.g.norm() * std::max(0.0, level - y);
    rho = eos.density(p);
}

const SoilZone& soilZone(const Dictionary& b, const CaseSettings& settings)
{
    const std::string name = b.get<std::string>("zone");
    if (const SoilZone* zone = settings.zone(name)) return *zone;
    std::set<std::string> names;
    for (const auto& z : settings.zones) names.insert(z.name);
    const std::string near = nearestWord(name, names);
    b.fail("zone", "soil zone '" + name + "' is not defined in constant/porousProperties" +
                       (near.empty() ? std::string() : "; did you mean '" + near + "'?"));
}

namespace {

// The porosity of the least porous zone (1 without zones).
double leastPorosity(const CaseSettings& s)
{
    double porosity = 1.0;
    for (const SoilZone& z : s.zones) porosity = std::min(porosity, z.porosity);
    return porosity;
}

} // namespace

std::string supportNote(const CaseSettings& s)
{
    if (!s.poreWater || s.zones.empty()) return "";
    const double porosity = leastPorosity(s);
    std::ostringstream m;
    m << " (with waterInSoil pore, water spreads through the pores of the least porous zone, porosity " << porosity
      << ", to h = " << s.schemes.hOverDp * poreSmoothingRatio(porosity) << " dp)";
    return m.str();
}

int supportLayers(const CaseSettings& s)
{
    double h = s.schemes.hOverDp;
    if (s.poreWater) h *= poreSmoothingRatio(leastPorosity(s)); // water spread through the pores (SoilCoupling.H)
    return int(std::ceil(2.0 * h - 1e-9));
}

} // namespace seep
