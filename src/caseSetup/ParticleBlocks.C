#include "ParticleBlocks.H"

#include "BlockOverlaps.H"
#include "SteadySolutionFile.H"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace seep {

namespace {

const std::set<std::string> blockTypes{"fluid", "soil", "wall", "inlet", "outlet"};

// `key (x0 y0) (x1 y1);` (also accepted inside one more pair of parentheses)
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

// Lattice points (i + 1/2) dp inside [lo, hi) along one axis, measured from lo.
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

OpenBoundary readOpenBoundary(const std::string& name, const Dictionary& b, double dp, int defaultLayers)
{
    b.checkKeywords({"type", "plane", "direction", "level", "levelTable", "layers", "base", "top"});
    OpenBoundary o;
    o.name = name;
    o.kind = b.get<std::string>("type") == "inlet" ? Kind::inlet : Kind::outlet;
    o.plane = b.get<double>("plane");
    o.direction = b.getOrDefault<double>("direction", 1.0);
    if (o.direction != 1.0 && o.direction != -1.0) b.fail("direction", "direction is +1 or -1 (along x)");
    o.base = b.getOrDefault<double>("base", 0.0);
    double highest;
    if (b.found("levelTable"))
    {
        if (b.found("level")) b.fail("level", "give either level (constant) or levelTable ((time level) ...), not both");
        for (const auto& row : b.getVectorList("levelTable", 2))
        {
            if (!o.levelTable.empty() && !(row[0] > o.levelTable.back().first))
                b.fail("levelTable", "the times of levelTable must increase");
            if (!(row[1] > o.base)) b.fail("levelTable", "every level of levelTable must lie above base");
            o.levelTable.emplace_back(row[0], row[1]);
        }
        if (o.levelTable.empty()) b.fail("levelTable", "levelTable needs at least one (time level) pair");
        o.level = o.levelTable.front().second;
        highest = o.level;
        for (const auto& [t, l] : o.levelTable) highest = std::max(highest, l);
    }
    else
    {
        o.level = b.get<double>("level");
        if (!(o.level > o.base)) b.fail("level", "level must lie above base");
        highest = o.level;
    }
    o.top = b.getOrDefault<double>("top", highest);
    if (!(o.top > o.base)) b.fail("top", "top must lie above base");
    o.layers = b.getOrDefault<int>("layers", defaultLayers);
    if (o.layers < defaultLayers)
        b.fail("layers", "an open boundary needs at least " + std::to_string(defaultLayers) +
                             " layers to fill the kernel support (2 h)");
    o.dp = dp;
    return o;
}

// The zone a soil block names; an unknown name is an error with the nearest defined one suggested.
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

// A fluid block with `surface seepPotentialFoam;`: the water of the steady seepage solution that
// seepPotentialFoam wrote (postProcessing/seepPotentialFoam/head.vti), on the lattice of the box
// below the steady free surface, with its pore pressure and Darcy velocity.
void addSteadySeepageWater(ParticleTable& t, const Dictionary& b, const Box2& box, const std::filesystem::path& caseDir,
                           const CaseSettings& settings, double dp, long& id)
{
    b.getWord("surface", {"seepPotentialFoam"});
    if (b.found("level") || b.found("U"))
        b.fail(b.found("level") ? "level" : "U",
               "a block filled from the steady seepage solution (surface seepPotentialFoam) takes its level and U "
               "from it: remove this entry");
    const auto file = caseDir / "postProcessing/seepPotentialFoam/head.vti";
    SteadySolutionFile f;
    try
    {
        f = readSteadySolutionFile(file);
    }
    catch (const std::runtime_error& e)
    {
        b.fail("surface", e.what());
    }
    const SteadySolution& s = f.solution;
    const double L = s.nx * s.hx, tol = 1e-9 * std::max(1.0, L);
    if (box.lower[0] < f.x0 - tol || box.upper[0] > f.x0 + L + tol || box.lower[1] < f.y0 - tol)
        b.fail("box", "the box must lie within the soil block that seepPotentialFoam solved (x from " +
                          std::to_string(f.x0) + " to " + std::to_string(f.x0 + L) + ", above y = " +
                          std::to_string(f.y0) + ")");
    const auto& eos = settings.constants.eos;
    const double g = settings.g.norm();
    for (double y : lattice(box.lower[1], box.upper[1], dp))
        for (double x : lattice(box.lower[0], box.upper[0], dp))
        {
            const double xl = x - f.x0, yl = y - f.y0;
            if (yl > s.surfaceAt(xl)) continue;
            const double p = eos.rho0 * g * s.pressureHeadAt(xl, yl);
            t.add({x, y, 0.0}, {s.qxAt(xl, yl), s.qyAt(xl, yl), 0.0}, p, eos.density(p), eos.rho0 * dp * dp, 1.0,
                  long(Kind::fluid), id++, -1);
        }
}

double readSpacing(const Dictionary& d)
{
    const double dp = d.get<double>("dp");
    if (!(dp > 0.0)) d.fail("dp", "dp must be positive");
    return dp;
}

int supportLayers(const CaseSettings& s) { return int(std::ceil(2.0 * s.schemes.hOverDp - 1e-9)); }

// A block thinner than the kernel support (2h) is a feature that dp does not resolve: its water,
// pressure and drag come from particles that see mostly the outside. Legal (a thin layer of tail
// water), hence a warning with the dp that would resolve it.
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

// The level of a fluid block is its free surface: the particles above it would start without pressure.
void checkFluidLevel(const Dictionary& b, const Box2& box, double level, double dp)
{
    if (level < box.upper[1] - 0.5 * dp)
    {
        std::ostringstream m;
        m << "level " << level << " lies " << (level < box.lower[1] ? "below the bottom" : "inside")
          << " of the box (y from " << box.lower[1] << " to " << box.upper[1]
          << "): the water above it would hang without pressure; the level is the free surface, at or above the "
             "box's top (lower the box's top to the level)";
        b.fail("level", m.str());
    }
}

// An inlet or outlet level above the top of the dam (every soil block and every filled wall block,
// as a weir on its foundation) overtops it; one below every soil block does not reach it. Both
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
              << ", the top of the soil and filled wall blocks): water will flow over the dam";
        else if (lowest < base)
            m << o.name << "'s level " << lowest << " lies below the base of the soil blocks (y = " << base
              << "): its water does not reach them";
        if (!m.str().empty()) dicts[k]->warn(key, m.str());
    }
}

} // namespace

std::vector<SoilBlock> readSoilBlocks(const Dictionary& d, const CaseSettings& settings)
{
    std::vector<SoilBlock> soil;
    for (const auto& [name, b] : d.getDictList("blocks"))
        if (b.getWord("type", blockTypes) == "soil") soil.push_back({name, &soilZone(b, settings), readBox(b)});
    return soil;
}

ParticleBlocks readParticleBlocks(const Dictionary& d, const CaseSettings& settings)
{
    ParticleBlocks pb;
    pb.dp = readSpacing(d);
    for (const auto& [name, b] : d.getDictList("blocks"))
    {
        const std::string type = b.getWord("type", blockTypes);
        if (type == "inlet" || type == "outlet")
            pb.boundaries.push_back(readOpenBoundary(name, b, pb.dp, supportLayers(settings)));
    }
    if (d.found("domain"))
    {
        const auto v = readCorners(d, "domain");
        pb.hasDomain = true;
        pb.domain = Box2{{v[0][0], v[0][1]}, {v[1][0], v[1][1]}};
    }
    // last: a parameter left unused by an error in a block (`box` broken, `$damHeight` unread) is
    // reported after that error
    d.checkKeywords({"dp", "blocks", "domain"});
    return pb;
}

ParticleTable generateParticles(const Dictionary& d, const CaseSettings& settings,
                                const std::filesystem::path& caseDir)
{
    const double dp = readSpacing(d);
    const auto& eos = settings.constants.eos;
    const double g = settings.g.norm();
    const double fluidMass = eos.rho0 * dp * dp;
    ParticleTable t;
    for (const auto& z : settings.zones) t.zoneNames.push_back(z.name);
    long id = 0;
    const int support = supportLayers(settings);
    std::vector<BlockRows> rows;
    std::vector<Box2> soilBoxes, solidWalls;
    std::vector<OpenBoundary> open;
    const auto blockList = d.getDictList("blocks");
    std::vector<const Dictionary*> openDicts;

    auto hydrostatic = [&](double level, double y, double& p, double& rho) {
        p = eos.rho0 * g * std::max(0.0, level - y);
        rho = eos.density(p);
    };

    for (const auto& [name, b] : blockList)
    {
        const std::string type = b.getWord("type", blockTypes);
        if (!rows.empty()) rows.back().end = t.size();
        rows.push_back({name, type, b.where(), t.size(), t.size()});
        if (type == "fluid")
        {
            b.checkKeywords({"type", "box", "level", "U", "surface"});
            const Box2 box = readBox(b);
            requireMultiple(b, "box", box.upper[0] - box.lower[0], dp);
            requireMultiple(b, "box", box.upper[1] - box.lower[1], dp);
            warnIfUnresolved(b, name, "its water", std::min(box.upper[0] - box.lower[0], box.upper[1] - box.lower[1]),
                             dp, support);
            if (b.found("surface"))
            {
                addSteadySeepageWater(t, b, box, caseDir, settings, dp, id);
                continue;
            }
            const double level = b.getOrDefault<double>("level", box.upper[1]);
            checkFluidLevel(b, box, level, dp);
            std::vector<double> u0{0.0, 0.0};
            if (b.found("U")) u0 = b.getNumbers("U", 2);
            for (double y : lattice(box.lower[1], box.upper[1], dp))
                for (double x : lattice(box.lower[0], box.upper[0], dp))
                {
                    double p, rho;
                    hydrostatic(level, y, p, rho);
                    t.add({x, y, 0.0}, {u0[0], u0[1], 0.0}, p, rho, fluidMass, 1.0, long(Kind::fluid), id++, -1);
                }
        }
        else if (type == "soil")
        {
            b.checkKeywords({"type", "box", "zone"});
            const Box2 box = readBox(b);
            requireMultiple(b, "box", box.upper[0] - box.lower[0], dp);
            requireMultiple(b, "box", box.upper[1] - box.lower[1], dp);
            warnIfUnresolved(b, name, "the soil", std::min(box.upper[0] - box.lower[0], box.upper[1] - box.lower[1]),
                             dp, support);
            soilBoxes.push_back(box);
            const SoilZone* zone = &soilZone(b, settings);
            const long zi = long(zone - settings.zones.data());
            for (double y : lattice(box.lower[1], box.upper[1], dp))
                for (double x : lattice(box.lower[0], box.upper[0], dp))
                    t.add({x, y, 0.0}, {0.0, 0.0, 0.0}, 0.0, zone->partialDensity,
                          zone->partialDensity * dp * dp, zone->porosity, long(Kind::soil), id++, zi);
        }
        else if (type == "wall")
        {
            b.checkKeywords({"type", "box", "sides", "layers"});
            Box2 box = readBox(b);
            const int layers = b.getOrDefault<int>("layers", support);
            // Dummy particles must fill the support of the water at the wall (docs/model.md, walls)
            if (layers < support)
                b.fail("layers", "a wall needs at least " + std::to_string(support) +
                                     " layers to fill the kernel support (2h) of the water beside it");
            auto addWall = [&](const Box2& w) {
                for (double y : lattice(w.lower[1], w.upper[1], dp))
                    for (double x : lattice(w.lower[0], w.upper[0], dp))
                        t.add({x, y, 0.0}, {0.0, 0.0, 0.0}, 0.0, eos.rho0, fluidMass, 0.0, long(Kind::wall), id++, -1);
            };
            if (!b.found("sides"))
            {
                requireMultiple(b, "box", box.upper[0] - box.lower[0], dp);
                requireMultiple(b, "box", box.upper[1] - box.lower[1], dp);
                warnIfUnresolved(b, name, "the wall (unless another wall block backs it)",
                                 std::min(box.upper[0] - box.lower[0], box.upper[1] - box.lower[1]), dp, support);
                solidWalls.push_back(box);
                addWall(box);
                continue;
            }
            std::set<std::string> sides;
            for (const Token& tok : b.entry("sides").tokens)
            {
                if (tok.type == Token::Type::punctuation) continue;
                const std::set<std::string> valid{"bottom", "top", "left", "right"};
                if (!valid.count(tok.text))
                {
                    const std::string near = nearestWord(tok.text, valid);
                    throw InputError(tok.where.file, tok.where.line,
                                     "keyword 'sides': unknown side '" + tok.text +
                                         "' (bottom, top, left, right)" +
                                         (near.empty() ? std::string() : "; did you mean '" + near + "'?"));
                }
                sides.insert(tok.text);
            }
            const double t0 = layers * dp;
            const double x0 = box.lower[0] - (sides.count("left") ? t0 : 0.0);
            const double x1 = box.upper[0] + (sides.count("right") ? t0 : 0.0);
            if (sides.count("bottom")) addWall(Box2{{x0, box.lower[1] - t0}, {x1, box.lower[1]}});
            if (sides.count("top")) addWall(Box2{{x0, box.upper[1]}, {x1, box.upper[1] + t0}});
            if (sides.count("left")) addWall(Box2{{box.lower[0] - t0, box.lower[1]}, {box.lower[0], box.upper[1]}});
            if (sides.count("right")) addWall(Box2{{box.upper[0], box.lower[1]}, {box.upper[0] + t0, box.upper[1]}});
        }
        else // inlet or outlet buffer
        {
            const OpenBoundary o = readOpenBoundary(name, b, dp, support);
            open.push_back(o);
            openDicts.push_back(&b);
            if (std::lround((std::min(o.level, o.top) - o.base) / dp) < support)
                b.warn(o.levelTable.empty() ? "level" : "levelTable",
                       "the water column of " + name + " (level - base) is fewer than the " + std::to_string(support) +
                           " dp of the kernel support (2h): dp does not resolve it");
            // the rows that refillBuffer (OpenBoundaryState.H) keeps full during the run
            for (int r = 0; r < o.rows(); ++r)
                for (int k = 0; k < o.layers; ++k)
                {
                    const double y = o.rowHeight(r), x = o.xAt(-(double(k) + 0.5) * dp);
                    double p, rho;
                    hydrostatic(o.level, y, p, rho);
                    t.add({x, y, 0.0}, {0.0, 0.0, 0.0}, p, rho, fluidMass, 1.0, long(o.kind), id++, -1);
                }
        }
    }
    if (!rows.empty()) rows.back().end = t.size();
    readParticleBlocks(d, settings); // the domain and the keywords, once every block has been read
    checkBlockOverlaps(t, rows, dp);
    warnAboutCrest(open, soilBoxes, solidWalls, openDicts);
    return t;
}

} // namespace seep
