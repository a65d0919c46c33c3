#include "SystemBuilder.H"

#include <algorithm>

namespace seep {

System<2> buildSystem(const ParticleTable& t, const CaseSettings& settings, const ParticleBlocks& blocks,
                      const std::string& tableDir)
{
    System<2> sys;
    sys.constants = settings.constants;
    sys.g = Vec<2>(settings.g[0], settings.g[1]);
    sys.dp = blocks.dp;
    sys.h = settings.schemes.hOverDp * blocks.dp;
    sys.boundaries = blocks.boundaries;

    // room for the water and buffers read, plus a tenth for what the buffers will add (without it
    // the arrays' geometric growth could leave up to half of their memory unused)
    const auto fluidCount = std::count_if(t.type.begin(), t.type.end(), [](long k) {
        return Kind(k) == Kind::fluid || Kind(k) == Kind::inlet || Kind(k) == Kind::outlet;
    });
    sys.fluid.reserve(std::size_t(fluidCount * 1.1) + 16);

    long maxId = -1;
    Vec<2> lo = Vec<2>::Constant(1e300), hi = Vec<2>::Constant(-1e300);
    for (std::size_t i = 0; i < t.size(); ++i)
    {
        const Vec<2> x(t.positions[i][0], t.positions[i][1]);
        const Vec<2> u(t.U[i][0], t.U[i][1]);
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
        maxId = std::max(maxId, t.id[i]);
        switch (Kind(t.type[i]))
        {
        case Kind::fluid:
        case Kind::inlet:
        case Kind::outlet:
            sys.fluid.add(x, u, t.rho[i], t.p[i], t.mass[i], Kind(t.type[i]), t.id[i]);
            break;
        case Kind::wall:
            sys.wall.x.push_back(x);
            sys.wall.v.push_back(Vec<2>::Zero());
            sys.wall.vNoSlip.push_back(Vec<2>::Zero());
            sys.wall.rho.push_back(settings.constants.eos.rho0);
            sys.wall.p.push_back(0.0);
            sys.wall.mass.push_back(t.mass[i]);
            sys.wall.id.push_back(t.id[i]);
            break;
        case Kind::soil:
        {
            const std::string& zoneName = t.zoneNames.at(std::size_t(t.zone[i]));
            const SoilZone* z = settings.zone(zoneName);
            if (!z)
                throw InputError(tableDir + "/soilZones", 0,
                                 "soil zone '" + zoneName +
                                     "' of the particles is not defined in constant/porousProperties");
            sys.soil.x.push_back(x);
            sys.soil.volume.push_back(t.mass[i] / z->partialDensity);
            sys.soil.mass.push_back(t.mass[i]);
            sys.soil.porosity.push_back(z->porosity);
            sys.soil.dragLinear.push_back(z->drag.linear);
            sys.soil.dragQuadratic.push_back(z->drag.quadratic);
            sys.soil.zone.push_back(int(z - settings.zones.data()));
            sys.soil.id.push_back(t.id[i]);
            break;
        }
        }
    }
    sys.nextId = maxId + 1;
    if (t.size() == 0) throw InputError(tableDir, 0, "holds no particles");

    if (blocks.hasDomain)
    {
        sys.domainMin = Vec<2>(blocks.domain.lower[0], blocks.domain.lower[1]);
        sys.domainMax = Vec<2>(blocks.domain.upper[0], blocks.domain.upper[1]);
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

ParticleTable toTable(const System<2>& sys, const std::vector<std::string>& zoneNames)
{
    ParticleTable t;
    t.zoneNames = zoneNames;
    const auto& f = sys.fluid;
    for (std::size_t i = 0; i < f.size(); ++i)
        t.add({f.x[i][0], f.x[i][1], 0.0}, {f.v[i][0], f.v[i][1], 0.0}, f.p[i], f.rho[i], f.mass[i],
              f.porosity[i], long(f.kind[i]), f.id[i], -1);
    const auto& w = sys.wall;
    for (std::size_t i = 0; i < w.size(); ++i)
        t.add({w.x[i][0], w.x[i][1], 0.0}, {0.0, 0.0, 0.0}, w.p[i], w.rho[i], w.mass[i], 0.0, long(Kind::wall),
              w.id[i], -1);
    const auto& s = sys.soil;
    for (std::size_t i = 0; i < s.size(); ++i)
        t.add({s.x[i][0], s.x[i][1], 0.0}, {0.0, 0.0, 0.0}, 0.0, s.mass[i] / s.volume[i], s.mass[i],
              s.porosity[i], long(Kind::soil), s.id[i], s.zone[i]);
    return t;
}

} // namespace seep
