#include "SystemBuilder.H"

#include "SoilCoupling.H"

#include <algorithm>

namespace seep {

namespace {

template<class T>
void release(std::vector<T>& a)
{
    std::vector<T>().swap(a);
}

} // namespace

System<2> buildSystem(ParticleTable&& t, const CaseSettings& settings, const ParticleBlocks& blocks,
                      const std::string& tableDir)
{
    if (t.size() == 0) throw InputError(tableDir, 0, "holds no particles");
    System<2> sys;
    sys.constants = settings.constants;
    sys.g = Vec<2>(settings.g[0], settings.g[1]);
    sys.dp = blocks.dp;
    sys.h = settings.schemes.hOverDp * blocks.dp;
    sys.conditions = blocks.conditions;
    sys.drainX = drainPoints(blocks.drains, blocks.dp);

    // Column by column, each freed once used: the table and the sets never both exist whole.
    const std::size_t n = t.size();
    std::vector<Kind> kinds(n);
    for (std::size_t i = 0; i < n; ++i) kinds[i] = Kind(t.type[i]);
    release(t.type);
    const auto fluidCount = std::size_t(std::count_if(
        kinds.begin(), kinds.end(), [](Kind k) { return k == Kind::fluid || k == Kind::inlet || k == Kind::outlet; }));
    // room for a tenth more water from the buffers (capacity costs no memory until it is used)
    const std::size_t capacity = std::size_t(fluidCount * 1.1) + 16;
    auto& f = sys.fluid;
    f.x.reserve(capacity);
    auto& w = sys.wall;
    auto& s = sys.soil;

    std::vector<const SoilZone*> zoneOf; // of each soil particle
    for (std::size_t i = 0; i < n; ++i)
        if (kinds[i] == Kind::soil)
        {
            const std::string& zoneName = t.zoneNames.at(std::size_t(t.zone[i]));
            const SoilZone* z = settings.zone(zoneName);
            if (!z)
                throw InputError(tableDir + "/soilZones", 0,
                                 "soil zone '" + zoneName +
                                     "' of the particles is not defined in constant/porousProperties");
            zoneOf.push_back(z);
        }
    release(t.zone);

    // Calls put(set, value) for each row of `column` in order, then frees it.
    const auto distribute = [&](auto& column, auto put) {
        for (std::size_t i = 0; i < n; ++i) put(kinds[i], column[i]);
        release(column);
    };
    const auto isFluid = [](Kind k) { return k != Kind::wall && k != Kind::soil; };
    // A column that only the water keeps: its rows of water into `into`, converted.
    const auto toWater = [&](auto& column, auto& into, auto convert) {
        into.reserve(capacity);
        distribute(column, [&](Kind k, const auto& value) {
            if (isFluid(k)) into.push_back(convert(value));
        });
    };
    const auto same = [](auto value) { return value; };
    const auto vec2 = [](const Vector3& u) { return Vec<2>(u[0], u[1]); };

    Vec<2> lo = Vec<2>::Constant(1e300), hi = Vec<2>::Constant(-1e300);
    distribute(t.positions, [&](Kind k, const Vector3& r) {
        const Vec<2> x(r[0], r[1]);
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
        (isFluid(k) ? f.x : k == Kind::wall ? w.x : s.x).push_back(x);
    });
    toWater(t.U, f.v, vec2);
    toWater(t.rho, f.rho, same);
    toWater(t.p, f.p, same);
    f.mass.reserve(capacity);
    distribute(t.mass, [&](Kind k, double m) {
        (isFluid(k) ? f.mass : k == Kind::wall ? w.mass : s.mass).push_back(m);
    });
    long maxId = -1;
    f.id.reserve(capacity);
    distribute(t.id, [&](Kind k, long id) {
        maxId = std::max(maxId, id);
        (isFluid(k) ? f.id : k == Kind::wall ? w.id : s.id).push_back(id);
    });
    release(t.porosity); // the soil zones' porosity is the one in force (constant/porousProperties)
    const bool lagged = settings.schemes.timeScheme == TimeScheme::verlet;
    if (lagged && !t.U0.empty()) // the Verlet scheme's step before (ParticleTable.H)
    {
        toWater(t.U0, f.v0, vec2);
        toWater(t.rho0, f.rho0, same);
        toWater(t.diffusion0, f.diffusion0, [](double d) { return float(d); });
    }
    release(t.U0);
    release(t.rho0);
    release(t.diffusion0);
    f.kind.reserve(capacity);
    for (Kind k : kinds)
        if (isFluid(k)) f.kind.push_back(k);
    release(kinds);
    sys.nextId = maxId + 1;

    const double rho0 = settings.constants.eos.rho0;
    w.v.assign(w.size(), Vec<2>::Zero());
    w.vNoSlip.assign(w.size(), Vec<2>::Zero());
    w.rho.assign(w.size(), rho0);
    w.p.assign(w.size(), 0.0);
    // a bedded zone among the soil's makes the linear drag a tensor (SoilCoupling.H); without one
    // its deviator arrays are not allocated
    const bool bedded =
        std::any_of(zoneOf.begin(), zoneOf.end(), [](const SoilZone* z) { return z->anisotropy != 1.0; });
    for (std::size_t j = 0; j < s.size(); ++j)
    {
        const SoilZone& z = *zoneOf[j];
        s.volume.push_back(s.mass[j] / z.partialDensity);
        s.porosity.push_back(z.porosity);
        if (bedded)
        {
            const BeddedLinearDrag b = beddedLinearDrag(z.drag.linear, z.anisotropy, z.beddingAngle);
            s.dragLinear.push_back(b.isotropic);
            s.dragDeviator.push_back(Deviator<2>(b.xx, b.xy));
        }
        else
            s.dragLinear.push_back(z.drag.linear);
        s.dragQuadratic.push_back(z.drag.quadratic);
        s.zone.push_back(int(&z - settings.zones.data()));
    }
    // pore water (SoilCoupling.H): rho is the water's partial density; a particle's smoothing
    // length grows with its pore space, at most to that of the least porous zone's
    const bool pore = settings.poreWater && sys.hasSoil();
    f.use({lagged, sys.hasSoil(), bedded, pore,
           settings.schemes.shifting.coefficient > 0.0}); // keeps what v0, rho0 and diffusion0 were given above
    if (pore)
    {
        double porosity = 1.0;
        for (const SoilZone* z : zoneOf) porosity = std::min(porosity, z->porosity);
        sys.hMaxOverH = poreSmoothingRatio(porosity);
    }

    // the sheet piles' lines (walls/ThinWalls.H): not particles of the time directories
    std::vector<std::array<Vec<2>, 2>> lines;
    for (const auto& s : blocks.thinWalls) lines.push_back({Vec<2>(s[0][0], s[0][1]), Vec<2>(s[1][0], s[1][1])});
    sys.thinWalls.build(lines, blocks.dp);

    if (blocks.hasDomain)
    {
        sys.domainMin = Vec<2>(blocks.domain.lower[0], blocks.domain.lower[1]);
        sys.domainMax = Vec<2>(blocks.domain.upper[0], blocks.domain.upper[1]);
        sys.removeOutsideDomain = true;
    }
    else
    {
        // the particles' bounding box, four kernel supports wider, and room above for splashes
        const double margin = 4.0 * 2.0 * sys.h;
        sys.domainMin = lo - Vec<2>::Constant(margin);
        sys.domainMax = hi + Vec<2>::Constant(margin);
        sys.domainMax[1] += 0.5 * (hi[1] - lo[1]);
    }
    return sys;
}

ParticleColumns columnsOf(const System<2>& sys, const std::vector<std::string>& zoneNames)
{
    // rows: water (fluid and buffers), then walls, then soil
    const std::size_t nf = sys.fluid.size(), nw = sys.wall.size();
    const auto& f = sys.fluid;
    const auto& w = sys.wall;
    const auto& s = sys.soil;
    const auto vector3 = [](const Vec<2>& v) { return Vector3{v[0], v[1], 0.0}; };
    const auto row = [nf, nw](std::size_t r, auto fluid, auto wall, auto soil) {
        return r < nf ? fluid(r) : r < nf + nw ? wall(r - nf) : soil(r - nf - nw);
    };
    ParticleColumns c;
    c.size = nf + nw + s.size();
    c.zoneNames = zoneNames;
    c.position = [&, row, vector3](std::size_t r) {
        return row(
            r, [&](std::size_t i) { return vector3(f.x[i]); }, [&](std::size_t i) { return vector3(w.x[i]); },
            [&](std::size_t i) { return vector3(s.x[i]); });
    };
    c.U = [&, row, vector3](std::size_t r) {
        return row(
            r, [&](std::size_t i) { return vector3(f.v[i]); },
            [](std::size_t) {
                return Vector3{0, 0, 0};
            },
            [](std::size_t) {
                return Vector3{0, 0, 0};
            });
    };
    c.p = [&, row](std::size_t r) {
        return row(
            r, [&](std::size_t i) { return f.p[i]; }, [&](std::size_t i) { return w.p[i]; },
            [](std::size_t) { return 0.0; });
    };
    c.rho = [&, row](std::size_t r) {
        return row(
            r, [&](std::size_t i) { return f.rho[i]; }, [&](std::size_t i) { return w.rho[i]; },
            [&](std::size_t i) { return s.mass[i] / s.volume[i]; });
    };
    c.mass = [&, row](std::size_t r) {
        return row(
            r, [&](std::size_t i) { return f.mass[i]; }, [&](std::size_t i) { return w.mass[i]; },
            [&](std::size_t i) { return s.mass[i]; });
    };
    c.porosity = [&, row](std::size_t r) {
        return row(
            r, [&](std::size_t i) { return f.use().soil ? f.porosity[i] : 1.0; }, [](std::size_t) { return 0.0; },
            [&](std::size_t i) { return s.porosity[i]; });
    };
    c.type = [&, row](std::size_t r) {
        return row(
            r, [&](std::size_t i) { return long(f.kind[i]); }, [](std::size_t) { return long(Kind::wall); },
            [](std::size_t) { return long(Kind::soil); });
    };
    c.id = [&, row](std::size_t r) {
        return row(
            r, [&](std::size_t i) { return f.id[i]; }, [&](std::size_t i) { return w.id[i]; },
            [&](std::size_t i) { return s.id[i]; });
    };
    c.zone = [&, row](std::size_t r) {
        return row(
            r, [](std::size_t) { return -1L; }, [](std::size_t) { return -1L; },
            [&](std::size_t i) { return long(s.zone[i]); });
    };
    if (f.use().lagged) // the Verlet scheme's step before, for an exact resume (zero off the water)
    {
        c.U0 = [&, row, vector3](std::size_t r) {
            return row(
                r, [&](std::size_t i) { return vector3(f.v0[i]); },
                [](std::size_t) {
                    return Vector3{0, 0, 0};
                },
                [](std::size_t) {
                    return Vector3{0, 0, 0};
                });
        };
        c.rho0 = [&, row](std::size_t r) {
            return row(
                r, [&](std::size_t i) { return f.rho0[i]; }, [](std::size_t) { return 0.0; },
                [](std::size_t) { return 0.0; });
        };
        c.diffusion0 = [&, row](std::size_t r) {
            return row(
                r, [&](std::size_t i) { return double(f.diffusion0[i]); }, [](std::size_t) { return 0.0; },
                [](std::size_t) { return 0.0; });
        };
    }
    return c;
}

ParticleColumns stepStartColumnsOf(const System<2>& sys, const std::vector<std::string>& zoneNames)
{
    ParticleColumns c = columnsOf(sys, zoneNames);
    const std::size_t nf = sys.fluid.size();
    const auto& f = sys.fluid;
    const auto& eos = sys.constants.eos;
    const auto current = c; // the wall and soil rows are the same at both instants
    c.position = [&f, nf, current](std::size_t r) {
        return r < nf ? Vector3{f.x0[r][0], f.x0[r][1], 0.0} : current.position(r);
    };
    c.U = [&f, nf, current](std::size_t r) { return r < nf ? Vector3{f.v0[r][0], f.v0[r][1], 0.0} : current.U(r); };
    c.rho = [&f, nf, current](std::size_t r) { return r < nf ? f.rho0[r] : current.rho(r); };
    c.p = [&f, &eos, nf, current](std::size_t r) {
        return r < nf ? (f.kind[r] == Kind::fluid ? eos.pressure(f.rho0[r]) : f.p[r]) : current.p(r);
    };
    c.U0 = nullptr;
    c.rho0 = nullptr;
    c.diffusion0 = nullptr;
    return c;
}

} // namespace seep
