#include "CaseSettings.H"

#include "DragLawTable.H"
#include "WeaklyCompressibleTerms.H"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace seep {

const SoilZone* CaseSettings::zone(const std::string& name) const
{
    for (const SoilZone& z : zones)
        if (z.name == name) return &z;
    return nullptr;
}

PhysicalConstants readTransportProperties(const Dictionary& d)
{
    d.checkKeywords({"rho0", "mu", "c0", "B", "gamma"});
    PhysicalConstants c;
    c.eos.rho0 = d.getQuantityOrDefault("rho0", Dimension::density, 1000.0);
    if (!(c.eos.rho0 > 0.0)) d.fail("rho0", "rho0 must be positive");
    c.mu = d.getQuantityOrDefault("mu", Dimension::dynamicViscosity, 1.0e-3);
    if (c.mu < 0.0) d.fail("mu", "mu must not be negative");
    c.eos.gamma = d.getQuantityOrDefault("gamma", Dimension::dimensionless, 7.0);
    if (!(c.eos.gamma >= 1.0)) d.fail("gamma", "gamma must be at least 1");
    if (d.found("c0") == d.found("B"))
        d.fail(d.found("c0") ? "B" : "c0", "give exactly one of c0 (speed of sound, m/s) or B (Pa)");
    if (d.found("c0"))
        c.eos.c0 = d.getQuantity("c0", Dimension::velocity);
    else
    {
        const double B = d.getQuantity("B", Dimension::pressure);
        if (!(B > 0.0)) d.fail("B", "B must be positive");
        c.eos.c0 = std::sqrt(B * c.eos.gamma / c.eos.rho0);
    }
    if (!(c.eos.c0 > 0.0)) d.fail("c0", "c0 must be positive");
    return c;
}

Eigen::Vector3d readGravity(const Dictionary& d)
{
    d.checkKeywords({"dimensions", "value"});
    if (d.found("dimensions")) // OpenFOAM's [kg m s K mol (A cd)]: an acceleration
    {
        std::vector<double> exponents;
        bool numbers = true;
        const auto& tokens = d.entry("dimensions").tokens;
        for (std::size_t i = 0; i < tokens.size(); ++i)
        {
            const bool bracket = (i == 0 && tokens[i].text == "[") || (i + 1 == tokens.size() && tokens[i].text == "]");
            if (bracket) continue;
            if (tokens[i].type != Token::Type::number)
                numbers = false;
            else
                exponents.push_back(std::strtod(tokens[i].text.c_str(), nullptr)); // 1e400: inf, no throw
        }
        const std::vector<double> acceleration{0, 1, -2, 0, 0, 0, 0};
        const bool ok = numbers && (exponents.size() == 5 || exponents.size() == 7) &&
                        std::equal(exponents.begin(), exponents.end(), acceleration.begin());
        if (!ok)
            d.fail("dimensions", "g is an acceleration: dimensions [0 1 -2 0 0 0 0]; " + d.foundText("dimensions"));
    }
    const auto v = d.getVectorQuantity("value", 3, Dimension::acceleration);
    return Eigen::Vector3d(v[0], v[1], v[2]);
}

SchemeSettings readSchemes(const Dictionary& d)
{
    std::set<std::string> keywords{"kernel",      "hByDp",           "timeIntegration",
                                   "VerletSteps", "dragIntegration", "particleShifting"};
    keywords.merge(termKeywords<WeaklyCompressibleTerms>()); // densityDiffusion, viscosity, ...
    d.checkKeywords(keywords);
    SchemeSettings s;
    const std::string k = d.getWordOrDefault("kernel", {"WendlandC6", "WendlandC2", "cubicSpline"}, "WendlandC6");
    s.kernel = k == "WendlandC6"   ? KernelType::wendlandC6
               : k == "WendlandC2" ? KernelType::wendlandC2
                                   : KernelType::cubicSpline;
    s.hOverDp = d.getOrDefault<double>("hByDp", SchemeSettings{}.hOverDp);
    if (!(s.hOverDp >= 0.9 && s.hOverDp <= 4.0))
        d.fail("hByDp", "hByDp must lie between 0.9 and 4 (the kernel support is 2 h)");
    if (d.found("densityDiffusion"))
    {
        const Dictionary& dd = d.subDict("densityDiffusion");
        dd.checkKeywords({"type", "delta"});
        const std::string t = dd.getWord("type", {"none", "MolteniColagrossi", "Fourtakas"});
        s.diffusion = t == "none"                ? DiffusionType::none
                      : t == "MolteniColagrossi" ? DiffusionType::molteniColagrossi
                                                 : DiffusionType::fourtakas;
        s.delta = dd.getOrDefault<double>("delta", SchemeSettings{}.delta);
        if (!(s.delta >= 0.0 && s.delta <= 1.0)) dd.fail("delta", "delta must lie between 0 and 1");
    }
    if (d.found("viscosity"))
    {
        const Dictionary& v = d.subDict("viscosity");
        v.checkKeywords({"laminar", "artificial"});
        s.laminarViscosity = v.getOrDefault<bool>("laminar", true);
        s.artificialAlpha = v.getOrDefault<double>("artificial", 0.0);
        if (s.artificialAlpha < 0.0) v.fail("artificial", "the artificial viscosity alpha must not be negative");
    }
    s.timeScheme = d.getWordOrDefault("timeIntegration", {"symplectic", "Verlet"}, "Verlet") == "Verlet"
                       ? TimeScheme::verlet
                       : TimeScheme::symplectic;
    if (d.found("VerletSteps"))
    {
        if (s.timeScheme != TimeScheme::verlet)
            d.fail("VerletSteps", "VerletSteps applies to timeIntegration Verlet only");
        s.verletSteps = d.get<int>("VerletSteps");
        if (s.verletSteps < 1) d.fail("VerletSteps", "VerletSteps must be at least 1 (1: every step an Euler step)");
    }
    if (d.found("particleShifting"))
    {
        const Dictionary& ps = d.subDict("particleShifting");
        ps.checkKeywords({"coefficient", "surface", "maxShift"});
        ShiftingSettings& sh = s.shifting;
        sh.coefficient = ps.getOrDefault<double>("coefficient", 1.0);
        sh.surface = ps.getOrDefault<double>("surface", sh.surface);
        sh.maxShift = ps.getOrDefault<double>("maxShift", sh.maxShift);
        if (!(sh.coefficient >= 0.0)) ps.fail("coefficient", "the shifting coefficient must not be negative");
        if (!(sh.maxShift > 0.0 && sh.maxShift <= 0.5)) ps.fail("maxShift", "maxShift must lie in (0, 0.5] (of h)");
        if (!(sh.surface > 0.0 && sh.surface < 1.0))
            ps.fail("surface", "surface is a fraction of a full kernel's position divergence: between 0 and 1");
        if (sh.coefficient > 0.0 && s.kernel != KernelType::wendlandC6)
            d.fail("particleShifting", "particleShifting is available with kernel WendlandC6 only (the kernel it "
                                       "was measured with, docs/accuracy.md)");
    }
    // Verlet's centred update cannot take the drag explicitly (readCaseSettings), so its default is exact.
    const bool verlet = s.timeScheme == TimeScheme::verlet;
    s.drag = d.getWordOrDefault("dragIntegration", {"explicit", "exact"}, verlet ? "exact" : "explicit") == "exact"
                 ? DragIntegration::exact
                 : DragIntegration::explicitEuler;
    return s;
}

std::vector<SoilZone> readPorousProperties(const Dictionary& d, const PhysicalConstants& c, double g)
{
    d.checkKeywords({"zones", "waterInSoil"});
    std::vector<SoilZone> zones;
    if (!d.found("zones")) return zones;
    const Dictionary& all = d.subDict("zones");
    for (const Entry& e : all.entries())
    {
        if (!e.isDict()) all.fail(e.keyword, "each soil zone is a sub-dictionary: " + e.keyword + " { ... }");
        const Dictionary& z = *e.dict;
        z.checkKeywords(
            {"dragLaw", "D50", "k", "K", "porosity", "rhoPartial", "rhoIntrinsic", "anisotropy", "beddingAngle"});
        SoilZone s;
        s.name = e.keyword;
        s.law = z.getWord("dragLaw", DragLawTable::types());
        const auto law = DragLawTable::constructor(s.law)(z);

        // porosity, given directly or from the soil's partial and intrinsic densities
        const bool densities = z.found("rhoPartial") || z.found("rhoIntrinsic");
        if (z.found("porosity") == densities)
            z.fail("porosity", "give either porosity or both rhoPartial and rhoIntrinsic");
        double rhoIntrinsic = 2650.0;
        if (densities)
        {
            s.partialDensity = z.getQuantity("rhoPartial", Dimension::density);
            rhoIntrinsic = z.getQuantity("rhoIntrinsic", Dimension::density);
            if (!(rhoIntrinsic > 0.0)) z.fail("rhoIntrinsic", "rhoIntrinsic must be positive");
            s.porosity = 1.0 - s.partialDensity / rhoIntrinsic;
            if (!(s.partialDensity > 0.0)) z.fail("rhoPartial", "rhoPartial must be positive");
        }
        else
        {
            s.porosity = z.getQuantity("porosity", Dimension::dimensionless);
            s.partialDensity = (1.0 - s.porosity) * rhoIntrinsic;
        }
        if (!(s.porosity > 0.0 && s.porosity < 1.0))
            z.fail(densities ? "rhoPartial" : "porosity", "the porosity must lie strictly between 0 and 1");

        // permeability: exactly one of D50 (Kozeny-Carman, eq. 8), k, or hydraulic conductivity K
        const int given = int(z.found("D50")) + int(z.found("k")) + int(z.found("K"));
        if (given != 1)
            z.fail(z.found("D50") ? "D50"
                   : z.found("k") ? "k"
                                  : "K",
                   "give exactly one of D50 (m), k (intrinsic permeability, m2) or K (hydraulic conductivity, m/s)");
        if (z.found("D50"))
        {
            const double d50 = z.getQuantity("D50", Dimension::length);
            if (!(d50 > 0.0)) z.fail("D50", "D50 must be positive");
            s.permeability = kozenyCarman(s.porosity, d50);
        }
        else if (z.found("k"))
        {
            s.permeability = z.getQuantity("k", Dimension::permeability);
            if (!(s.permeability > 0.0)) z.fail("k", "k must be positive");
        }
        else
        {
            const double K = z.getQuantity("K", Dimension::hydraulicConductivity);
            if (!(K > 0.0)) z.fail("K", "K must be positive");
            if (!(c.mu > 0.0)) z.fail("K", "K needs a positive viscosity mu in transportProperties");
            s.permeability = K * c.mu / (c.eos.rho0 * g); // K = k rho g / mu
        }
        if (!(c.mu > 0.0)) z.fail("dragLaw", "the drag law needs a positive viscosity mu in transportProperties");
        s.drag = law->coefficients(s.permeability, s.porosity, c.mu);

        // bedding: the permeability above is along it; across it anisotropy times that
        s.anisotropy = z.getQuantityOrDefault("anisotropy", Dimension::dimensionless, 1.0);
        if (!(s.anisotropy > 0.0))
            z.fail("anisotropy",
                   "anisotropy (K across the bedding over K along it) must be positive; " + z.foundText("anisotropy"));
        const double degrees = z.getQuantityOrDefault("beddingAngle", Dimension::dimensionless, 0.0);
        if (!(degrees >= -180.0 && degrees <= 180.0))
            z.fail("beddingAngle", "beddingAngle (degrees from +x, counterclockwise) must lie between -180 and 180; " +
                                       z.foundText("beddingAngle"));
        s.beddingAngle = degrees * (M_PI / 180.0);
        zones.push_back(s);
    }
    return zones;
}

bool readPoreWater(const Dictionary& d)
{
    return d.getWordOrDefault("waterInSoil", {"superficial", "pore"}, "superficial") == "pore";
}

CaseSettings readCaseSettings(const std::filesystem::path& caseDir)
{
    CaseSettings s;
    s.constants = readTransportProperties(Dictionary::readFile(caseDir / "constant/transportProperties"));
    s.g = readGravity(Dictionary::readFile(caseDir / "constant/g"));
    const auto dictionary = std::make_shared<const Dictionary>(Dictionary::readFile(caseDir / "system/sphSchemes"));
    const Dictionary& schemes = *dictionary;
    s.schemes = readSchemes(schemes);
    s.schemes.dictionary = dictionary;
    const auto porous = caseDir / "constant/porousProperties";
    if (std::filesystem::exists(porous))
    {
        const Dictionary d = Dictionary::readFile(porous);
        s.zones = readPorousProperties(d, s.constants, s.g.norm());
        s.poreWater = readPoreWater(d);
    }
    // The centred Verlet update v(n+1) = v(n-1) + 2 dt a(n) of a damping term a = -lambda v has
    // a spurious root of modulus lambda dt + sqrt(1 + (lambda dt)^2) > 1: it grows every step
    // (docs/accuracy.md, the Verlet scheme, has the Darcy dam that diverged so).
    if (!s.zones.empty() && s.schemes.timeScheme == TimeScheme::verlet &&
        s.schemes.drag == DragIntegration::explicitEuler)
        schemes.fail("dragIntegration", "timeIntegration Verlet cannot take the soil's drag explicitly: its centred "
                                        "update amplifies a damping term every step; use dragIntegration exact "
                                        "(the default with Verlet) or timeIntegration symplectic");
    // pore water's smoothing length varies with its water fraction: the shift's surface and
    // concentration (terms/ParticleShifting.H) are written for one
    if (s.poreWater && s.schemes.shifting.coefficient > 0.0)
        schemes.fail("particleShifting", "particleShifting is not available with waterInSoil pore (constant/"
                                         "porousProperties): the shift assumes one smoothing length for all water");
    return s;
}

} // namespace seep
