#include "ParticleBlocks.H"

#include "BlockOverlaps.H"
#include "BlockType.H"
#include "RateEvaluator.H"
#include "SoilCoupling.H"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

namespace seep {

namespace {

// Pore water (constant/porousProperties `waterInSoil pore`; soil/SoilCoupling.H): the water the
// blocks put on the lattice holds the pore space there, its mass the water fraction
// phi_w of its place times that of free water, and its velocity the pore velocity, the blocks'
// (Darcy) velocity over phi_w. phi_w is the solver's, from the same soil and walls and kernel.
void fillPores(ParticleTable& t, const CaseSettings& settings, double dp, const std::vector<Region>& drains)
{
    System<2> sys;
    sys.constants = settings.constants;
    sys.dp = dp;
    sys.h = settings.schemes.hOverDp * dp;
    sys.drainX = drainPoints(drains, dp);
    std::vector<std::size_t> water;
    for (std::size_t i = 0; i < t.size(); ++i)
    {
        const Vec<2> x(t.positions[i][0], t.positions[i][1]);
        const Kind k = Kind(t.type[i]);
        if (k == Kind::soil)
        {
            const SoilZone& z = settings.zones.at(std::size_t(t.zone[i]));
            sys.soil.x.push_back(x);
            sys.soil.volume.push_back(t.mass[i] / z.partialDensity);
            sys.soil.porosity.push_back(z.porosity);
        }
        else if (k == Kind::wall)
        {
            sys.wall.x.push_back(x);
            sys.wall.mass.push_back(t.mass[i]);
        }
        else
            water.push_back(i);
    }
    if (sys.soil.x.empty()) return;
    sys.soil.dragLinear.assign(sys.soil.x.size(), 0.0);
    sys.soil.dragQuadratic.assign(sys.soil.x.size(), 0.0);
    const auto [lo, hi] = boundingBox(sys.soil.x);
    sys.domainMin = lo;
    sys.domainMax = hi;
    // the solver's kernel (RateEvaluator: W, support), as makeRateEvaluator picks it
    const auto kernel = makeRateEvaluator(settings.schemes, sys);
    sys.setUpCellLists(kernel->support());
    for (std::size_t i : water)
    {
        const Vec<2> x(t.positions[i][0], t.positions[i][1]);
        const double phi = detail::sampleSoil<false>(sys, *kernel, x).waterFraction();
        t.mass[i] *= phi;
        for (double& u : t.U[i]) u /= phi;
    }
}

double readSpacing(const Dictionary& d)
{
    const double dp = d.get<double>("dp");
    if (!(dp > 0.0)) d.fail("dp", "dp must be positive");
    return dp;
}

// An inlet or outlet level above the top of the dam (every soil block, every filled wall block and
// sheet pile, as a weir on its foundation) overtops it; one below every soil block does not reach it. Both
// legal, neither a seepage case. (A buffer whose top lies below its level is a closed conduit: its
// level is a head, not a free surface.)
void warnAboutCrest(const std::vector<OpenBoundary>& open, const std::vector<Box2>& soil,
                    const std::vector<Box2>& solidWalls, const std::vector<const Dictionary*>& dicts)
{
    if (soil.empty()) return;
    double crest = soil.front().upper[1], base = soil.front().lower[1];
    for (const Box2& s : soil) crest = std::max(crest, s.upper[1]), base = std::min(base, s.lower[1]);
    for (const Box2& w : solidWalls) crest = std::max(crest, w.upper[1]);
    for (std::size_t k = 0; k < open.size(); ++k)
    {
        const OpenBoundary& o = open[k];
        double highest = o.level, lowest = o.level;
        for (const auto& [t, l] : o.levelTable) highest = std::max(highest, l), lowest = std::min(lowest, l);
        highest = std::min(highest, o.top); // under a top below its level the buffer is a closed conduit
        const std::string key = o.levelTable.empty() ? "level" : "levelTable";
        std::ostringstream m;
        if (highest > crest + 0.5 * o.dp)
            m << o.name << "'s level " << highest << " lies above the dam crest (y = " << crest
              << ", the top of the soil, filled wall blocks and sheet piles): water will flow over the dam";
        else if (lowest < base)
            m << o.name << "'s level " << lowest << " lies below the base of the soil blocks (y = " << base
              << "): its water does not reach them";
        if (!m.str().empty()) dicts[k]->warn(key, m.str());
    }
}

// Each buffer claims the band along x from its far end to two spacings into the domain
// (OpenBoundary::claims); a particle in two bands would belong to two reservoirs at once.
void checkSeparateBuffers(const std::vector<OpenBoundary>& open, const std::vector<const Dictionary*>& dicts)
{
    const auto band = [](const OpenBoundary& o) {
        const double a = o.xAt(-o.depth() - 2.0 * o.dp), b = o.xAt(2.0 * o.dp);
        return std::pair<double, double>(std::min(a, b), std::max(a, b));
    };
    for (std::size_t j = 0; j < open.size(); ++j)
        for (std::size_t i = 0; i < j; ++i)
        {
            const auto [a0, a1] = band(open[i]);
            const auto [b0, b1] = band(open[j]);
            if (!(b0 < a1 && a0 < b1)) continue;
            std::ostringstream m;
            m << "the buffers of " << open[i].name << " and " << open[j].name << " overlap along x (x from " << a0
              << " to " << a1 << " and from " << b0 << " to " << b1
              << ", each buffer with two spacings on either side): water there would belong to both; move one plane";
            dicts[j]->fail("plane", m.str());
        }
}

std::optional<Box2> readDomain(const Dictionary& d)
{
    if (!d.found("domain")) return std::nullopt;
    const auto v = readCorners(d, "domain");
    return Box2{{v[0][0], v[0][1]}, {v[1][0], v[1][1]}};
}

} // namespace

std::unique_ptr<BlockType> makeBlockType(const Dictionary& b) { return BlockTypeTable::select(b, "type")(); }

std::vector<SoilBlock> readSoilBlocks(const Dictionary& d, const CaseSettings& settings)
{
    std::vector<SoilBlock> soil;
    for (const auto& [name, b] : d.getDictList("blocks"))
        if (makeBlockType(b)->material() == BlockMaterial::soil)
        {
            const Region region = readRegion(b, readSpacing(d), readDomain(d));
            soil.push_back({name, &soilZone(b, settings), region.bounds, region});
        }
    return soil;
}

std::vector<Vec<2>> drainPoints(const std::vector<Region>& drains, double dp)
{
    std::vector<Vec<2>> x;
    for (const Region& r : drains)
        for (const Point2& p : r.lattice(dp)) x.emplace_back(p[0], p[1]);
    return x;
}

ParticleBlocks readParticleBlocks(const Dictionary& d, const CaseSettings& settings)
{
    ParticleBlocks pb;
    pb.dp = readSpacing(d);
    const int support = supportLayers(settings);
    const auto blockList = d.getDictList("blocks");
    std::vector<const Dictionary*> openDicts;
    for (const auto& [name, b] : blockList)
    {
        const auto type = makeBlockType(b);
        if (auto o = type->boundary(name, b, pb.dp, support))
        {
            pb.boundaries.push_back(*o);
            openDicts.push_back(&b);
        }
        if (auto c = type->condition(name, b, pb.dp, support)) pb.conditions.push_back(c);
    }
    checkSeparateBuffers(pb.boundaries, openDicts);
    const auto domain = readDomain(d);
    if (domain)
    {
        pb.hasDomain = true;
        pb.domain = *domain;
    }
    for (const auto& [name, b] : blockList)
    {
        const auto type = makeBlockType(b);
        for (const auto& s : type->thinWalls(b, pb.dp, domain)) pb.thinWalls.push_back(s);
        if (type->material() == BlockMaterial::drain) pb.drains.push_back(readRegion(b, pb.dp, domain));
    }
    // last: a parameter left unused by an error in a block (`box` broken, `$damHeight` unread) is
    // reported after that error
    d.checkKeywords({"dp", "blocks", "domain"});
    return pb;
}

ParticleTable generateParticles(const Dictionary& d, const CaseSettings& settings, const std::filesystem::path& caseDir)
{
    ParticleTable t;
    for (const auto& z : settings.zones) t.zoneNames.push_back(z.name);
    BlockBuild build{settings, caseDir, readSpacing(d), supportLayers(settings), t, 0, readDomain(d), {}, {}, {},
                     {},       {}};
    std::vector<BlockRows> rows;
    const auto blockList = d.getDictList("blocks"); // alive to the end: build.openDicts points into it
    for (const auto& [name, b] : blockList)
        if (makeBlockType(b)->material() == BlockMaterial::drain)
            build.drains.push_back(readRegion(b, build.dp, build.domain));
    for (const auto& [name, b] : blockList)
    {
        const auto type = makeBlockType(b);
        if (!rows.empty()) rows.back().end = t.size();
        rows.push_back({name, b.get<std::string>("type"), type->material(), b.where(), t.size(), t.size()});
        type->generate(name, b, build);
    }
    if (!rows.empty()) rows.back().end = t.size();
    readParticleBlocks(d, settings); // the domain and the keywords, once every block has been read
    checkBlockOverlaps(t, rows, build.dp);
    if (settings.poreWater) fillPores(t, settings, build.dp, build.drains);
    warnAboutCrest(build.open, build.soilBounds, build.solidWalls, build.openDicts);
    return t;
}

} // namespace seep
