/*---------------------------------------------------------------------------*\
Description
    What a pair term of the fused pass (rates/FluidForces.H) is: a small type that adds one
    sum of the equations to the rates of particle a, pair by pair. The pass is declared by the
    list of its terms (terms/WeaklyCompressibleTerms.H); everything it does with a term comes
    from these members:

        static constexpr const char* name;      // in the divergence explanation
        static constexpr RateSlot slot;         // the rate it adds to: densityRate, diffusionRate
                                                // (d rho/dt, kept apart), acceleration (dv/dt) or
                                                // shifting (the shift's sums, not a rate)
        static constexpr unsigned actsOn;       // the neighbour sets: water | walls
        static constexpr bool splitBySet;       // explained per set: "name (water)", "name (walls)"
        static constexpr const char* keyword;   // its entry of system/sphSchemes (nullptr: none)
        static Term make(const TermContext&);   // its coefficients from the case
        bool active() const;                    // false: switched off in this case (run time)
        template<int D> void add(const Pair<D>&, Rates<D>&) const;

    A term switched off at run time costs one predictable branch a pair. Where that measurably
    costs, the pass is compiled without the term instead (WithoutTerm below; RateEvaluator.H does
    so for the laminar viscosity), besides the kernel, the other compile-time choice.

    A term with settings of its own reads them in make() from its `keyword` entry of
    system/sphSchemes (c.schemes.dictionary, null where a case is built without one: tests,
    benchmarks); readSchemes accepts the keywords of the listed terms.

Usage
    A new term is a header in terms/ and its line in the list of terms:

        struct SurfaceTension
        {
            static constexpr const char* name = "surface tension";
            static constexpr RateSlot slot = RateSlot::acceleration;
            static constexpr unsigned actsOn = water;
            static constexpr bool splitBySet = false;
            static constexpr const char* keyword = "surfaceTension";   // surfaceTension { sigma 0.07; }
            double sigma = 0.0;
            static SurfaceTension make(const TermContext& c)
            {
                const Dictionary* d = c.schemes.dictionary.get();
                return {d && d->found(keyword) ? d->subDict(keyword).get<double>("sigma") : 0.0};
            }
            bool active() const { return sigma > 0.0; }
            template<int D> void add(const Pair<D>& P, Rates<D>& R) const { ... }
        };

See also
    docs/architecture.md (adding a pair term), terms/Pair.H
\*---------------------------------------------------------------------------*/
#pragma once

#include "EquationOfState.H"
#include "Pair.H"
#include "SchemeSettings.H"

#include <set>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

namespace seep {

// The neighbour sets a term can act on (bits of Term::actsOn).
enum NeighbourSetBit : unsigned { water = 1u, walls = 2u };

enum class RateSlot { densityRate, diffusionRate, acceleration, shifting };

// What a term's make() may read: the schemes of system/sphSchemes and the case's constants.
struct TermContext
{
    const SchemeSettings& schemes;
    double h;                       // smoothing length
    const TaitEquationOfState& eos; // rho0, c0
    double mu;                      // dynamic viscosity
    Vec<3> g;                       // gravity (the first D components used)
};

// Whether the list of terms Terms (a std::tuple) holds Term.
template<class Term, class Terms>
struct HasTermOf;
template<class Term, class... Ts>
struct HasTermOf<Term, std::tuple<Ts...>> : std::bool_constant<(std::is_same_v<Term, Ts> || ...)>
{};
template<class Term, class Terms>
inline constexpr bool hasTerm = HasTermOf<Term, Terms>::value;

// The list of terms Terms (a std::tuple) without Term: a pass compiled without it.
template<class Term, class Terms>
struct WithoutTermOf;
template<class Term, class... Ts>
struct WithoutTermOf<Term, std::tuple<Ts...>>
{
    using type = decltype(std::tuple_cat(
        std::declval<std::conditional_t<std::is_same_v<Term, Ts>, std::tuple<>, std::tuple<Ts>>>()...));
};
template<class Term, class Terms>
using WithoutTerm = typename WithoutTermOf<Term, Terms>::type;

// The list of terms Terms with Old replaced by New, in its place.
template<class Old, class New, class Terms>
struct ReplaceTermOf;
template<class Old, class New, class... Ts>
struct ReplaceTermOf<Old, New, std::tuple<Ts...>>
{
    using type = std::tuple<std::conditional_t<std::is_same_v<Old, Ts>, New, Ts>...>;
};
template<class Old, class New, class Terms>
using ReplaceTerm = typename ReplaceTermOf<Old, New, Terms>::type;

// The sphSchemes keywords of a list of terms (std::tuple<Terms...>).
template<class Terms>
std::set<std::string> termKeywords()
{
    std::set<std::string> k;
    std::apply(
        [&](auto... t) {
            const auto add = [&](const char* w) {
                if (w) k.insert(w);
            };
            (add(decltype(t)::keyword), ...);
        },
        Terms{});
    return k;
}

} // namespace seep
