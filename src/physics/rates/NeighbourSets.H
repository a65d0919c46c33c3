/*---------------------------------------------------------------------------*\
Description
    The neighbour sets a water particle a interacts with in the fused pass, each a view of a
    particle set and its cell list that sets up a Pair for every neighbour b within the support:

        WaterNeighbours  fluid and buffer particles (a itself excepted)
        WallNeighbours   dummy wall particles: b shows the viscous term its no-slip velocity
                         (walls/WallPressure.H), and a's negative pressure counts as zero, so
                         that a wall pushes but never pulls (a free surface does not stick to
                         it, no tension drags water into it)
        ThinWallNeighbours  the mirror images across a thin wall (walls/ThinWalls.H) of the
                         water and walls a sees, where the wall hides the view; as walls

    Where a lies within reach of a thin wall, the pass cuts every pair that sees through one
    (seenThrough); elsewhere no pair can, and the pass does not look (FluidForces::visitPairs).

    A set declares its bit (terms/Term.H: which terms act on it) and its label (the divergence
    explanation); pOverRho2a() gives a's p/rho^2 as the set sees it. A halo set
    (domain decomposition) is one more such view.

See also
    rates/FluidForces.H, terms/Pair.H
\*---------------------------------------------------------------------------*/
#pragma once

#include "System.H"
#include "Term.H"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

namespace seep {

// The shared pair set-up of every set: geometry, kernel gradient, b's mass, density, pressure
// and velocity. Pore water (soil/SoilCoupling.H): the kernel at the pair's smoothing length,
// P.hRatio h (set by the caller), b's partial density (its water fraction times its own), a
// wall's mass that of the water it mirrors, and the Darcy velocities' difference.
template<bool Pore, int D, class Kernel, class Set>
inline void setUpPair(Pair<D>& P, const Kernel& kernel, const Set& set, int b, const Vec<D>& va, const Vec<D>& dragA)
{
    if constexpr (Set::bit == water)
        P.dragDotR = set.drag ? 0.5 * (dragA + set.drag[b].template cast<double>()).dot(P.r) : 0.0;
    if constexpr (Pore)
    {
        P.gradW = kernel.F(std::sqrt(P.r2), kernel.invH / P.hRatio) * P.r;
        const double phib = set.phi[b];
        P.phib = phib;
        P.mb = Set::bit == walls ? phib * set.mass[b] : set.mass[b];
        P.rhob = phib * set.rho[b];
        P.qab = P.phia * va - phib * set.v[b];
    }
    else
    {
        P.gradW = kernel.F(std::sqrt(P.r2)) * P.r;
        P.mb = set.mass[b];
        P.rhob = set.rho[b];
    }
    const double invRhob = 1.0 / P.rhob;
    if constexpr (Set::bit == water) // b's enthalpy, of the water's own density
        P.eb = set.enthalpy(set.p[b], set.rho[b], Pore ? P.phib * invRhob : invRhob);
    P.Vb = P.mb * invRhob;
    P.pOverRho2b = set.p[b] * invRhob * invRhob;
    P.vab = va - set.v[b];
    P.vabVisc = va - set.viscousVelocity(b);
}

template<int D>
struct WaterNeighbours
{
    static constexpr unsigned bit = water;
    static constexpr const char* label = "water";
    static constexpr bool containsA = true; // a is one of them: skipped
    static constexpr bool thin = false;

    // the arrays' data, not the vectors: one load less a candidate in the pass
    const CellList<D>& cells;
    const Vec<D>* x;
    const double *mass, *rho, *p;
    const Vec<D>* v;
    const double *phi, *h; // pore water only (null otherwise): water fraction, smoothing length
    const VecF<D>* drag;   // with soil only (null otherwise): FluidParticles::drag
    const TaitEquationOfState::EnthalpyOfState enthalpy;

    const ThinWalls<D>& thinWalls;

    explicit WaterNeighbours(const System<D>& sys)
        : cells(sys.fluidCells), x(sys.fluid.x.data()), mass(sys.fluid.mass.data()), rho(sys.fluid.rho.data()),
          p(sys.fluid.p.data()), v(sys.fluid.v.data()), phi(sys.fluid.waterFraction.data()), h(sys.fluid.h.data()),
          drag(sys.fluid.drag.empty() ? nullptr : sys.fluid.drag.data()), enthalpy(sys.constants.eos.enthalpyOfState()),
          thinWalls(sys.thinWalls)
    {}
    const Vec<D>& viscousVelocity(int b) const { return v[b]; }
    // whether a (within reach of a thin wall) sees b only through one
    bool seenThrough(const Vec<D>& xa, int b) const
    {
        return thinWalls.fluidNear[std::size_t(b)] && thinWalls.blocks(xa, x[b]);
    }
    static double pOverRho2a(double value) { return value; }
};

template<int D>
struct WallNeighbours
{
    static constexpr unsigned bit = walls;
    static constexpr const char* label = "walls";
    static constexpr bool containsA = false;
    static constexpr bool thin = false;

    const CellList<D, 1>& cells;
    const std::vector<Vec<D>>& x;
    const std::vector<double>& mass;
    const std::vector<double>& rho;
    const std::vector<double>& p;
    const std::vector<Vec<D>>& v;
    const std::vector<Vec<D>>& vNoSlip;
    const double *phi, *h; // pore water only (null otherwise): of the water each dummy mirrors
    const ThinWalls<D>& thinWalls;

    explicit WallNeighbours(const System<D>& sys)
        : cells(sys.wallCells), x(sys.wall.x), mass(sys.wall.mass), rho(sys.wall.rho), p(sys.wall.p), v(sys.wall.v),
          vNoSlip(sys.wall.vNoSlip), phi(sys.wall.waterFraction.data()), h(sys.wall.h.data()), thinWalls(sys.thinWalls)
    {}
    const Vec<D>& viscousVelocity(int b) const { return vNoSlip[b]; }
    static double pOverRho2a(double value) { return std::max(0.0, value); }
    bool seenThrough(const Vec<D>& xa, int b) const
    {
        return thinWalls.wallNear[std::size_t(b)] && thinWalls.blocks(xa, x[std::size_t(b)]);
    }
};

// A mirror image across a thin wall (walls/ThinWalls.H): where it stands and what it carries.
template<int D>
struct MirrorImage
{
    Vec<D> x;
    double mass, rho, p;
    Vec<D> v, vViscous;
    double phi = 1.0, h = 0.0; // pore water only: the water fraction and smoothing length (0: the case's h)
};

template<int D>
struct ThinWallNeighbours
{
    static constexpr unsigned bit = walls;
    static constexpr const char* label = "thin walls";
    static constexpr bool containsA = false;
    static constexpr bool thin = true; // visited only by water within reach of a thin wall, by its images

    const System<D>& sys;

    explicit ThinWallNeighbours(const System<D>& s) : sys(s) {}
    static double pOverRho2a(double value) { return std::max(0.0, value); }

    // Calls f(image) for the image, within `support2` of xa, of each water particle and dummy
    // wall that xa sees, where it lies behind a segment as seen from xa. Pore water: an image
    // carries the water's partial density and mass (a dummy's: those of the water it mirrors),
    // its water fraction and smoothing length.
    template<class F>
    void forEachImage(const Vec<D>& xa, double support2, F&& f) const
    {
        const ThinWalls<D>& t = sys.thinWalls;
        const auto& w = sys.fluid;
        const auto& walls = sys.wall;
        const bool pore = sys.poreWater();
        const TaitEquationOfState& eos = sys.constants.eos;
        for (std::size_t k = 0; k < t.segments.size(); ++k)
        {
            if (!t.nearSegment(xa, k)) continue;
            const Vec<D> xm = t.mirror(xa, k); // images near xa are of particles near xm
            // rho the water's own density, continued hydrostatically to the image as a dummy's
            // state is (walls/WallPressure.H: exactly at rest), its pressure the equation of
            // state's (a dummy's image's cut at zero, as the dummy's); pore water: the image
            // carries the partial density phi rho
            const auto image = [&](const Vec<D>& xb, double mass, double rho, const Vec<D>& v, const Vec<D>& vViscous,
                                   double phi, double h, bool dummy) {
                const Vec<D> x = t.mirror(xb, k);
                if ((xa - x).squaredNorm() >= support2 || !t.crosses(xa, x, k) || t.blocks(xa, xb)) return;
                const double rhoImage = eos.continuedDensity(rho, sys.g.dot(x - xb));
                if (!(rhoImage > 0.0)) return; // continued into a vacuum: no water there
                const double p = eos.pressure(rhoImage);
                f(MirrorImage<D>{x, mass, phi * rhoImage, dummy ? std::max(0.0, p) : p, t.reflect(v, k), -vViscous, phi,
                                 h});
            };
            sys.fluidCells.forEachCandidate(xm, [&](int b) {
                const auto j = std::size_t(b);
                if (pore)
                {
                    const double phi = w.waterFraction[j];
                    image(w.x[j], w.mass[j], w.rho[j], w.v[j], w.v[j], phi, w.h[j], false);
                }
                else
                    image(w.x[j], w.mass[j], w.rho[j], w.v[j], w.v[j], 1.0, 0.0, false);
            });
            sys.wallCells.forEachCandidate(xm, [&](int b) {
                const auto j = std::size_t(b);
                // a dummy's image shows the viscous term the dummy's no-slip velocity, mirrored (image()
                // reverses what it is given: the no-slip image of water)
                const Vec<D> vViscous = -t.reflect(walls.vNoSlip[j], k);
                if (pore)
                {
                    const double phi = walls.waterFraction[j];
                    image(walls.x[j], phi * walls.mass[j], walls.rho[j], walls.v[j], vViscous, phi, walls.h[j], true);
                }
                else
                    image(walls.x[j], walls.mass[j], walls.rho[j], walls.v[j], vViscous, 1.0, 0.0, true);
            });
        }
    }
};

// The sets in the order the pass visits them (the walls after the water: their part of
// d rho/dt is what the water's alone leaves, FluidForces::wallLimited).
template<int D>
using NeighbourSets = std::tuple<WaterNeighbours<D>, WallNeighbours<D>, ThinWallNeighbours<D>>;

namespace detail {
template<int D, class... S>
std::tuple<S...> neighbourSetsOf(const System<D>& sys, std::tuple<S...>*)
{
    return std::tuple<S...>(S(sys)...);
}
} // namespace detail

// The views of sys's sets, in the order of NeighbourSets.
template<int D>
NeighbourSets<D> neighbourSetsOf(const System<D>& sys)
{
    return detail::neighbourSetsOf(sys, static_cast<NeighbourSets<D>*>(nullptr));
}

} // namespace seep
