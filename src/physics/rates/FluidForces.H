/*---------------------------------------------------------------------------*\
Description
    The fused neighbour pass over the water: continuity with density diffusion and the momentum
    equation (paper eqs. 13 and 15), declared by its list of pair terms (terms/Term.H,
    terms/WeaklyCompressibleTerms.H) and its neighbour sets (rates/NeighbourSets.H). For each
    fluid particle a:

        for each neighbour set S (water, then walls, then thin walls where a is near one):
            a's side of the pair for S (S.pOverRho2a)
            for each neighbour b of S within 2h:
                set up the pair P(a, b) once
                for each term T acting on S:  T.add(P, R)
        d rho_a/dt = wallLimited(continuity + diffusion)
        dv_a/dt    = R.dvdt + g

    The wall limiter: water moving away from a wall relaxes towards the rest density but not
    beyond it (continuity alone would leave a splash particle in tension: docs/stability.md, dam
    break): where the walls' part of d rho/dt would lower a density at or below rho0, it is
    dropped.

    explain() sums each term on each set alone over the same pairs (the divergence report,
    rates/Divergence.H); its labels come from the terms' names and the sets' labels.

    The kernel and the list of terms are template parameters (compile-time choices: the kernel
    sits in every pair, and a list without a term costs nothing for it); the terms of a list are
    switched at run time (active()). RateEvaluator.H picks the instances.

    Written for the compiler: each pair's Pair is a local of the innermost loop, the sets' views
    are made once a pass, and the visit of one particle is flattened (passOver), so that the pair
    and the sums stay in registers (docs/architecture.md).

Outputs (per fluid particle)
    drhodt, dvdt, isolated (no neighbour at all); with the Verlet scheme (use().lagged) also
    drhodtWall and drhodtDiffusion, the parts its update treats apart; with particle shifting
    (use().shifting) the shift's sums (terms/ParticleShifting.H).
\*---------------------------------------------------------------------------*/
#pragma once

#include "NeighbourSets.H"
#include "System.H"
#include "WeaklyCompressibleTerms.H"

#include <array>
#include <cmath>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace seep {

// One part of a particle's rates: one term on one neighbour set (or on all of them), or a
// contribution that is not a pair term (gravity, the wall limiter, the soil's drag).
template<int D>
struct RatePart
{
    std::string label;
    bool acceleration = false; // a part of dv/dt (else of d rho/dt)
    double drhodt = 0.0;
    Vec<D> dvdt = Vec<D>::Zero();
};

// The rates of one particle part by part, in the order of the list of terms.
template<int D>
struct RateBreakdown
{
    std::vector<RatePart<D>> parts;

    Vec<D> acceleration() const
    {
        Vec<D> a = Vec<D>::Zero();
        for (const auto& p : parts)
            if (p.acceleration) a += p.dvdt;
        return a;
    }
    double densityRate() const
    {
        double r = 0.0;
        for (const auto& p : parts)
            if (!p.acceleration) r += p.drhodt;
        return r;
    }
    const RatePart<D>* find(const std::string& label) const
    {
        for (const auto& p : parts)
            if (p.label == label) return &p;
        return nullptr;
    }
};

// Pore: water that fills the soil's pores (soil/SoilCoupling.H): each pair at the mean of its
// particles' smoothing lengths, its densities partial (terms/Pair.H).
template<int D, class Kernel, class Terms = WeaklyCompressibleTerms, bool Pore = false>
struct FluidForces
{
    Kernel kernel;
    Terms terms;

    // Builds each term from the case (Term::make).
    static FluidForces make(const Kernel& kernel, const TermContext& c)
    {
        return {kernel, std::apply([&](auto... t) { return Terms{decltype(t)::make(c)...}; }, Terms{})};
    }

    // Calls visit(P, set) for every neighbour of a within the support in every neighbour set,
    // and afterSet(set) after each set. False when a has no neighbour at all.
    template<class Visit, class AfterSet>
    bool visitPairs(const System<D>& sys, int a, Visit&& visit, AfterSet&& afterSet) const
    {
        return visitPairs(sys, neighbourSetsOf(sys), a, visit, afterSet);
    }

    // The same with the views of the neighbour sets made once (the pass makes them once for all
    // its particles). Only water within reach of a thin wall (walls/ThinWalls.H) looks at the
    // thin walls' dummies and at which pairs see through one: elsewhere the pass is as without.
    template<class Visit, class AfterSet>
    bool visitPairs(const System<D>& sys, const NeighbourSets<D>& sets, int a, Visit&& visit, AfterSet&& afterSet) const
    {
        if (!sys.thinWalls.empty() && sys.thinWalls.fluidNear[std::size_t(a)])
            return visitPairsOf<true>(sys, sets, a, visit, afterSet);
        return visitPairsOf<false>(sys, sets, a, visit, afterSet);
    }

private:
    template<bool NearThinWall, class Visit, class AfterSet>
    bool visitPairsOf(const System<D>& sys, const NeighbourSets<D>& sets, int a, Visit& visit, AfterSet& afterSet) const
    {
        const auto& f = sys.fluid;
        const double support2 = kernel.support() * kernel.support();
        // pore water: a's smoothing length over the case's, its water fraction and partial density
        [[maybe_unused]] const double ha = Pore ? f.h[a] * kernel.invH : 1.0;
        const double phia = Pore ? f.waterFraction[a] : 1.0;
        const double rhoa = Pore ? phia * f.rho[a] : f.rho[a], invRhoa = 1.0 / rhoa;
        const double pOverRho2a = f.p[a] * invRhoa * invRhoa;
        const double ea =
            std::get<WaterNeighbours<D>>(sets).enthalpy(f.p[a], f.rho[a], phia * invRhoa); // of the water's own density
        const Vec<D> xa = f.x[a], va = f.v[a];
        const Vec<D> dragA = f.drag.empty() ? Vec<D>::Zero() : Vec<D>(f.drag[a].template cast<double>());
        // the pair's smoothing length over the case's; false where b lies beyond the pair's support
        const auto pairReach = [&](Pair<D> & P, double hb) __attribute__((always_inline))
        {
            if constexpr (Pore)
            {
                P.hRatio = 0.5 * (ha + hb * kernel.invH);
                return P.r2 < support2 * P.hRatio * P.hRatio;
            }
            P.hRatio = 1.0;
            return P.r2 < support2;
        };
        bool alone = true;
        const auto visitSet = [&](const auto& set) __attribute__((always_inline))
        {
            using Set = std::decay_t<decltype(set)>;
            const double pOverRho2aSet = Set::pOverRho2a(pOverRho2a);
            if constexpr (Set::thin)
            {
                if constexpr (NearThinWall)
                    set.forEachImage(xa, support2 * sys.hMaxOverH * sys.hMaxOverH, [&](const MirrorImage<D>& m) {
                        Pair<D> P;
                        P.r = xa - m.x;
                        P.r2 = P.r.squaredNorm();
                        if (!pairReach(P, m.h)) return;
                        alone = false;
                        P.rhoa = rhoa;
                        P.invRhoa = invRhoa;
                        P.pOverRho2a = pOverRho2aSet;
                        P.phia = phia;
                        P.phib = m.phi;
                        if constexpr (Pore)
                        {
                            P.gradW = kernel.F(std::sqrt(P.r2), kernel.invH / P.hRatio) * P.r;
                            P.qab = phia * va - m.phi * m.v;
                        }
                        else
                            P.gradW = kernel.F(std::sqrt(P.r2)) * P.r;
                        P.mb = m.mass;
                        P.rhob = m.rho;
                        P.Vb = m.mass / m.rho;
                        P.pOverRho2b = m.p / (m.rho * m.rho);
                        P.vab = va - m.v;
                        P.vabVisc = va - m.vViscous;
                        visit(P, set);
                    });
            }
            else
                set.cells.forEachCandidate(xa, [&](int b) {
                    if constexpr (Set::containsA)
                        if (b == a) return;
                    Pair<D> P; // a local of each pair: the compiler keeps it in registers
                    P.r = xa - set.x[b];
                    P.r2 = P.r.squaredNorm();
                    if (!pairReach(P, Pore ? set.h[b] : 0.0)) return;
                    if constexpr (NearThinWall)
                        if (set.seenThrough(xa, b)) return;
                    alone = false;
                    P.rhoa = rhoa;
                    P.invRhoa = invRhoa;
                    P.pOverRho2a = pOverRho2aSet;
                    P.phia = phia;
                    P.phib = 1.0;
                    P.ea = ea;
                    setUpPair<Pore>(P, kernel, set, b, va, dragA);
                    visit(P, set);
                });
            afterSet(set);
        };
        std::apply([&](const auto&... set) { (visitSet(set), ...); }, sets);
        return !alone;
    }

public:
    static double wallLimited(double drhodt, double drhodtWater, double rhoa, double rho0)
    {
        return drhodt < drhodtWater && rhoa <= rho0 ? drhodtWater : drhodt;
    }

    // Adds every active term acting on `Set` to R.
    template<class Set>
    void addTerms(const Pair<D>& P, Rates<D>& R) const
    {
        std::apply(
            [&](const auto&... term) {
                const auto add = [&](const auto& t) {
                    if constexpr ((std::decay_t<decltype(t)>::actsOn & Set::bit) != 0)
                        if (t.active()) t.add(P, R);
                };
                (add(term), ...);
            },
            terms);
    }

    void operator()(System<D>& sys) const
    {
        const double rho0 = sys.constants.eos.rho0;
        const long n = long(sys.fluidCells.order().size());
        const bool keepParts = sys.fluid.use().lagged; // the Verlet update treats them apart
        const NeighbourSets<D> sets = neighbourSetsOf(sys);

#pragma omp parallel for schedule(static)
        for (long k = 0; k < n; ++k) passOver(sys, k, sets, keepParts, rho0);
    }

private:
    // The pass over the fluid particles, every call within it inlined (flatten): GCC 12 left the
    // per-set visit out of line otherwise, its captures in memory.
    __attribute__((flatten)) void passOver(System<D>& sys, long k, const NeighbourSets<D>& sets, bool keepParts,
                                           double rho0) const
    {
        auto& f = sys.fluid;
        const int a = sys.fluidCells.order()[std::size_t(k)];
        if (f.kind[a] != Kind::fluid) return;
        Rates<D> R;
        double drhodtWater = 0.0;
        const bool seen = visitPairs(
            sys, sets, a, [&](const Pair<D>& P, const auto& set) { addTerms<std::decay_t<decltype(set)>>(P, R); },
            [&](const auto& set) {
                if constexpr (std::decay_t<decltype(set)>::bit == water) drhodtWater = R.drhodt + R.diffusion;
            });
        const double drhodt = wallLimited(R.drhodt + R.diffusion, drhodtWater, f.rho[a], rho0);
        f.drhodt[a] = float(drhodt);
        if (keepParts)
        {
            f.drhodtWall[a] = float(drhodt - drhodtWater);
            f.drhodtDiffusion[a] = float(R.diffusion);
        }
        f.dvdt[a] = (R.dvdt + sys.g).template cast<float>();
        f.isolated[a] = !seen;
        // (compiled only into the passes whose list holds the term: the inverse and determinant
        // inlined into every pass lengthened the sanitizer build's compile by half)
        if constexpr (hasTerm<ParticleShifting, Terms>)
            if (f.use().shifting)
            {
                f.shiftGradC[a] = R.gradC.template cast<float>();
                // the density's gradient renormalised (B^-1: first-order exact in a truncated kernel
                // too); where B is near singular (a sheet, a droplet: det B below 2^-D, 1 in a full
                // kernel) the particle counts as a surface one (divergence 0), which does not shift
                const bool regular = R.B.determinant() > std::pow(0.5, D);
                f.shiftDivR[a] = regular ? float(R.B.trace()) : 0.0f;
                f.shiftGradRho[a] =
                    regular ? (R.B.inverse() * R.gradRho).template cast<float>().eval() : VecF<D>::Zero().eval();
            }
    }

public:
    // The rates of particle a part by part: each active term on each set it acts on (or on all
    // of them, splitBySet false), then gravity and the wall limiter; the same pairs as the pass.
    RateBreakdown<D> explain(const System<D>& sys, int a) const
    {
        RateBreakdown<D> b;
        constexpr std::size_t nTerms = std::tuple_size_v<Terms>, nSets = std::tuple_size_v<NeighbourSets<D>>;
        std::array<std::array<int, nSets>, nTerms> partOf{}; // index into b.parts, -1: none
        std::array<const char*, nSets> setLabel{};
        forEachSet([&](auto s, auto setType) { setLabel[s] = decltype(setType)::type::label; });
        forEachTerm([&](auto i, const auto& t) {
            using T = std::decay_t<decltype(t)>;
            int shared = -1;
            forEachSet([&](auto s, auto setType) {
                partOf[i][s] = -1;
                if (!((T::actsOn & decltype(setType)::type::bit) && t.active())) return;
                if (T::slot == RateSlot::shifting) return;                          // not a rate
                if (decltype(setType)::type::thin && sys.thinWalls.empty()) return; // no pile: no part
                if (T::splitBySet || shared < 0)
                {
                    RatePart<D> p;
                    p.label = T::splitBySet ? std::string(T::name) + " (" + setLabel[s] + ")" : T::name;
                    p.acceleration = T::slot == RateSlot::acceleration;
                    b.parts.push_back(p);
                    shared = int(b.parts.size()) - 1;
                }
                partOf[i][s] = shared;
            });
        });
        Rates<D> all; // every term together, as the pass sums them (for the wall limiter)
        double drhodtWater = 0.0;
        visitPairs(
            sys, a,
            [&](const Pair<D>& P, const auto& set) {
                using Set = std::decay_t<decltype(set)>;
                constexpr std::size_t s = setIndex<Set>();
                addTerms<Set>(P, all);
                forEachTerm([&](auto i, const auto& t) {
                    using T = std::decay_t<decltype(t)>;
                    if constexpr ((T::actsOn & Set::bit) != 0 && T::slot != RateSlot::shifting)
                    {
                        if (partOf[i][s] < 0) return;
                        Rates<D> R;
                        t.add(P, R);
                        RatePart<D>& p = b.parts[std::size_t(partOf[i][s])];
                        if constexpr (T::slot == RateSlot::acceleration)
                            p.dvdt += R.dvdt;
                        else
                            p.drhodt += T::slot == RateSlot::densityRate ? R.drhodt : R.diffusion;
                    }
                });
            },
            [&](const auto& set) {
                if constexpr (std::decay_t<decltype(set)>::bit == water) drhodtWater = all.drhodt + all.diffusion;
            });
        const double sum = all.drhodt + all.diffusion;
        b.parts.push_back({"gravity", true, 0.0, sys.g});
        b.parts.push_back({"wall limiter", false,
                           wallLimited(sum, drhodtWater, sys.fluid.rho[a], sys.constants.eos.rho0) - sum,
                           Vec<D>::Zero()});
        return b;
    }

private:
    template<class T>
    struct TypeTag
    {
        using type = T;
    };

    template<class F>
    void forEachTerm(F&& f) const
    {
        forEachIndex<std::tuple_size_v<Terms>>([&](auto i) { f(i, std::get<decltype(i)::value>(terms)); });
    }
    template<class F>
    static void forEachSet(F&& f)
    {
        forEachIndex<std::tuple_size_v<NeighbourSets<D>>>(
            [&](auto i) { f(i, TypeTag<std::tuple_element_t<decltype(i)::value, NeighbourSets<D>>>{}); });
    }
    template<std::size_t N, class F>
    static void forEachIndex(F&& f)
    {
        forEachIndexOf(f, std::make_index_sequence<N>{});
    }
    template<class F, std::size_t... I>
    static void forEachIndexOf(F& f, std::index_sequence<I...>)
    {
        (f(std::integral_constant<std::size_t, I>{}), ...);
    }
    template<class Set, std::size_t I = 0>
    static constexpr std::size_t setIndex()
    {
        if constexpr (std::is_same_v<std::tuple_element_t<I, NeighbourSets<D>>, Set>)
            return I;
        else
            return setIndex<Set, I + 1>();
    }
};

} // namespace seep
