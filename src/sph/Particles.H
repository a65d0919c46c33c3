// The three particle sets, each a structure of arrays (one std::vector per field).
//  - FluidParticles: everything that moves with the water: fluid particles and the inlet/outlet
//    buffer particles (whose state is imposed, not integrated).
//  - WallParticles: fixed dummy particles whose pressure follows the fluid (Adami et al. 2012).
//  - SoilParticles: fixed soil skeleton; the fluid only reads porosity and drag coefficients.
#pragma once

#include "Vector.H"

#include <cstdint>
#include <type_traits>
#include <vector>

namespace seep {

// Values written to the `type` field (stable: they are stored in case files).
enum class Kind : int { fluid = 0, wall = 1, soil = 2, inlet = 3, outlet = 4 };

template<int D>
struct FluidParticles
{
    std::vector<Vec<D>> x, v;
    std::vector<double> rho, p, mass;
    std::vector<Kind> kind;
    std::vector<long> id;

    // rates of the current evaluation
    std::vector<Vec<D>> dvdt;
    std::vector<double> drhodt;
    std::vector<double> drhodtDiffusion; // the density diffusion's part of drhodt
    std::vector<double> drhodtWall;      // the walls' part of drhodt (continuity with wall particles)
    std::vector<char> isolated; // no fluid or wall particle within the support (a droplet in air)
    // state at the start of the step (the integrator's predictor/corrector needs it)
    std::vector<Vec<D>> x0, v0;
    std::vector<double> rho0;
    std::vector<double> diffusion0; // drhodtDiffusion of the step before (VerletIntegrator.H)
    // seen from the soil (filled only when the case has soil)
    std::vector<double> soilShepard, porosity, dragLinear, dragQuadratic;

    std::size_t size() const { return x.size(); }

    void reserve(std::size_t n)
    {
        forEachArray([&](auto& a, const auto&) { a.reserve(n); });
    }

    void add(const Vec<D>& xi, const Vec<D>& vi, double rhoi, double pi, double mi, Kind k, long idi)
    {
        const std::size_t i = size();
        forEachArray([&](auto& a, const auto& fill) { a.resize(i + 1, fill); });
        x[i] = xi;
        v[i] = vi;
        rho[i] = rhoi;
        p[i] = pi;
        mass[i] = mi;
        kind[i] = k;
        id[i] = idi;
    }

    // Removes the particles with remove[i] true, keeping the order of the rest.
    template<class Pred>
    std::size_t removeIf(Pred remove)
    {
        std::size_t w = 0;
        const std::size_t n = size();
        for (std::size_t r = 0; r < n; ++r)
        {
            if (remove(r)) continue;
            if (w != r) forEachArray([&](auto& a, const auto&) { a[w] = a[r]; });
            ++w;
        }
        forEachArray([&](auto& a, const auto& fill) { a.resize(w, fill); });
        return n - w;
    }

    // Puts particle order[k] at place k, for every array (order: a permutation of 0..size-1).
    void permute(const std::vector<int>& order)
    {
        forEachArray([&](auto& a, const auto&) {
            std::remove_reference_t<decltype(a)> sorted(a.size());
            const long n = long(a.size());
#pragma omp parallel for schedule(static)
            for (long k = 0; k < n; ++k) sorted[k] = a[order[k]];
            a.swap(sorted);
        });
    }

private:
    // fn(array, value of a new entry) for every per-particle array: one list, so that adding,
    // removing and reordering cannot miss one
    template<class Fn>
    void forEachArray(Fn&& fn)
    {
        const Vec<D> zero = Vec<D>::Zero();
        fn(x, zero); fn(v, zero); fn(rho, 0.0); fn(p, 0.0); fn(mass, 0.0); fn(kind, Kind::fluid);
        fn(id, 0L); fn(dvdt, zero); fn(drhodt, 0.0); fn(drhodtDiffusion, 0.0); fn(drhodtWall, 0.0);
        fn(isolated, char(0)); fn(x0, zero); fn(v0, zero); fn(rho0, 0.0); fn(diffusion0, 0.0);
        fn(soilShepard, 0.0); fn(porosity, 1.0); fn(dragLinear, 0.0); fn(dragQuadratic, 0.0);
    }
};

template<int D>
struct WallParticles
{
    std::vector<Vec<D>> x;
    std::vector<double> rho, p, mass;
    std::vector<Vec<D>> v;       // the wall's own velocity (walls are fixed: zero)
    std::vector<Vec<D>> vNoSlip; // velocity seen by the viscous term: 2 v_wall - fluid average
    std::vector<long> id;
    std::size_t size() const { return x.size(); }
};

template<int D>
struct SoilParticles
{
    std::vector<Vec<D>> x;
    std::vector<double> mass;
    std::vector<double> volume;   // m_j / rho_j: the mixture volume the particle stands for
    std::vector<double> porosity; // 1 - soil volume fraction
    std::vector<double> dragLinear;    // mu / k  [kg/(m^3 s)]
    std::vector<double> dragQuadratic; // beta    [1/m]
    std::vector<int> zone;
    std::vector<long> id;
    std::size_t size() const { return x.size(); }
};

} // namespace seep
