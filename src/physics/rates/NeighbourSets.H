/*---------------------------------------------------------------------------*\
Description
    The neighbour sets a water particle a interacts with in the fused pass, each a view of a
    particle set and its cell list that sets up a Pair for every neighbour b within the support:

        WaterNeighbours  fluid and buffer particles (a itself excepted)
        WallNeighbours   dummy wall particles: b shows the viscous term its no-slip velocity
                         (walls/WallPressure.H), and a's negative pressure counts as zero, so
                         that a wall pushes but never pulls (a free surface does not stick to
                         it, no tension drags water into it)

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
// and velocity.
template<int D, class Kernel, class Set>
inline void setUpPair(Pair<D>& P, const Kernel& kernel, const Set& set, int b, const Vec<D>& va)
{
    P.gradW = kernel.F(std::sqrt(P.r2)) * P.r;
    P.mb = set.mass[b];
    P.rhob = set.rho[b];
    const double invRhob = 1.0 / P.rhob;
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

    // the arrays' data, not the vectors: one load less a candidate in the pass
    const CellList<D>& cells;
    const Vec<D>* x;
    const double *mass, *rho, *p;
    const Vec<D>* v;

    explicit WaterNeighbours(const System<D>& sys)
        : cells(sys.fluidCells), x(sys.fluid.x.data()), mass(sys.fluid.mass.data()), rho(sys.fluid.rho.data()),
          p(sys.fluid.p.data()), v(sys.fluid.v.data())
    {}
    const Vec<D>& viscousVelocity(int b) const { return v[b]; }
    static double pOverRho2a(double value) { return value; }
};

template<int D>
struct WallNeighbours
{
    static constexpr unsigned bit = walls;
    static constexpr const char* label = "walls";
    static constexpr bool containsA = false;

    const CellList<D, 1>& cells;
    const std::vector<Vec<D>>& x;
    const std::vector<double>& mass;
    const std::vector<double>& rho;
    const std::vector<double>& p;
    const std::vector<Vec<D>>& v;
    const std::vector<Vec<D>>& vNoSlip;

    explicit WallNeighbours(const System<D>& sys)
        : cells(sys.wallCells), x(sys.wall.x), mass(sys.wall.mass), rho(sys.wall.rho), p(sys.wall.p), v(sys.wall.v),
          vNoSlip(sys.wall.vNoSlip)
    {}
    const Vec<D>& viscousVelocity(int b) const { return vNoSlip[b]; }
    static double pOverRho2a(double value) { return std::max(0.0, value); }
};

// The sets in the order the pass visits them (the walls after the water: their part of
// d rho/dt is what the water's alone leaves, FluidForces::wallLimited).
template<int D>
using NeighbourSets = std::tuple<WaterNeighbours<D>, WallNeighbours<D>>;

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
