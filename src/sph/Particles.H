/*---------------------------------------------------------------------------*\
Description
    The three particle sets, each a structure of arrays (one std::vector per field).
     - FluidParticles: everything that moves with the water: fluid particles and the inlet/outlet
       buffer particles (whose state is imposed, not integrated).
     - WallParticles: fixed dummy particles whose pressure follows the fluid (Adami et al. 2012).
     - SoilParticles: fixed soil skeleton; the fluid only reads porosity and drag coefficients.
    A bedded soil's linear drag is a tensor mu k^-1 = dragLinear I + Dev, Dev its traceless part
    (docs/model.md section 2), stored as a Deviator: in 2-D (Dev_xx, Dev_xy), Dev_yy = -Dev_xx.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Vector.H"

#include <cstdint>
#include <type_traits>
#include <vector>

namespace seep {

// Values written to the `type` field (stable: they are stored in case files).
enum class Kind : std::uint8_t { fluid = 0, wall = 1, soil = 2, inlet = 3, outlet = 4 };
// Their names, in the order of the values (blockParticles' counts).
constexpr const char* kindNames[] = {"fluid", "wall", "soil", "inlet", "outlet"};
constexpr int kindCount = int(sizeof(kindNames) / sizeof(kindNames[0]));

// The independent components of the traceless part of a symmetric D x D tensor: in 2-D
// (T_xx, T_xy), T_yy = -T_xx.
template<int D>
using Deviator = Eigen::Matrix<double, D*(D + 1) / 2 - 1, 1>;

// The optional arrays of the water, each kept only where the case uses it (a term a case does
// not use costs nothing, memory included): `lagged` for the Verlet scheme (VerletIntegrator.H),
// `soil` for a case with soil (SoilCoupling.H), `anisotropic` for soil of which a zone is bedded
// (its permeability a tensor; with `soil`), `pore` for water that fills the soil's pores
// (constant/porousProperties `waterInSoil pore`, soil/SoilCoupling.H; with `soil`), `shifting`
// for particle shifting (system/sphSchemes `particleShifting`, terms/ParticleShifting.H).
struct FluidArrayUse
{
    bool lagged = false;
    bool soil = false;
    bool anisotropic = false;
    bool pore = false;
    bool shifting = false;
};

template<int D>
struct FluidParticles
{
    std::vector<Vec<D>> x, v;
    std::vector<double> rho, p, mass;
    std::vector<Kind> kind;
    std::vector<long> id;

    // rates of the current evaluation, in single precision: summed in double, rounded once when
    // stored (2^-24 relative, far below the scheme's errors: docs/performance.md, "Memory"),
    // 24 bytes a particle less
    std::vector<VecF<D>> dvdt;
    std::vector<float> drhodt;
    std::vector<char> isolated; // no fluid or wall particle within the support (a droplet in air)
    // state at the start of the step (the integrators' n; WallContact.H puts particles back to x0)
    std::vector<Vec<D>> x0, v0;
    std::vector<double> rho0;

    // use().lagged only: the parts of drhodt that the Verlet update treats apart
    std::vector<float> drhodtDiffusion; // the density diffusion's part
    std::vector<float> drhodtWall;      // the walls' part (continuity with wall particles)
    std::vector<float> diffusion0;      // drhodtDiffusion of the step before
    // use().soil only: the soil seen by each water particle (dragLinear: the isotropic part of
    // mu k^-1, mu/k in an isotropic soil)
    std::vector<double> soilShepard, porosity, dragLinear, dragQuadratic;
    // use().soil only: the drag's deceleration Lambda v of each water particle at the state of the
    // last evaluation (zero in free water and in the buffers), which the pressure gradient
    // balances in steady seepage (terms/DensityDiffusion.H)
    std::vector<VecF<D>> drag;
    // use().anisotropic only: the traceless part of mu k^-1 (zero in isotropic soil)
    std::vector<Deviator<D>> dragDeviator;
    // use().pore only: the water's volume fraction of the mixture (1 in free water, the porosity
    // in soil) and each particle's smoothing length (soil/SoilCoupling.H)
    std::vector<double> waterFraction, h;
    // use().shifting only, from the last evaluation (terms/ParticleShifting.H): the concentration's
    // gradient, the position divergence and the density's gradient (renormalised)
    std::vector<VecF<D>> shiftGradC;
    std::vector<float> shiftDivR;
    std::vector<VecF<D>> shiftGradRho;

    std::size_t size() const { return x.size(); }
    const FluidArrayUse& use() const { return use_; }

    // The volume of mixture a particle stands for, m / (phi_w rho): its water's volume over the
    // water fraction (the SPH volume of sums and interpolations).
    double mixtureVolume(std::size_t i) const
    {
        return use_.pore ? mass[i] / (rho[i] * waterFraction[i]) : mass[i] / rho[i];
    }

    // Sizes every array in use to size() (new entries: zero rates, porosity 1; capacity that of
    // x) and frees the optional arrays that `u` leaves out. SystemBuilder fills x, v, rho, p,
    // mass, kind and id first and calls this after, so the rest never coexists with the table read.
    void use(FluidArrayUse u)
    {
        use_ = u;
        forEachArray([&](auto& a, const auto& fill) {
            a.reserve(x.capacity());
            a.resize(size(), fill);
        });
        forEachOptional([&](auto& a, const auto&, bool used) {
            if (!used) std::remove_reference_t<decltype(a)>().swap(a);
        });
    }

    void reserve(std::size_t n)
    {
        forEachArray([&](auto& a, const auto&) { a.reserve(n); });
    }

    void add(const Vec<D>& xi, const Vec<D>& vi, double rhoi, double pi, double mi, Kind k, long idi)
    {
        const std::size_t i = size();
        forEachArray([&](auto& a, const auto& fill) { a.resize(i + 1, fill); });
        x[i] = x0[i] = xi; // a new particle's state before is its own
        v[i] = v0[i] = vi;
        rho[i] = rho0[i] = rhoi;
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
    // In place, cycle by cycle: no second copy of an array (16 bytes a particle at the peak
    // otherwise); after the first sort the order is near the identity and the cycles short.
    void permute(const std::vector<int>& order)
    {
        const std::size_t n = size();
        std::vector<bool> placed;
        forEachArray([&](auto& a, const auto&) {
            placed.assign(n, false);
            for (std::size_t start = 0; start < n; ++start)
            {
                if (placed[start]) continue;
                auto held = a[start]; // the value that the cycle's last place takes
                std::size_t k = start;
                for (;;)
                {
                    placed[k] = true;
                    const std::size_t from = std::size_t(order[k]);
                    if (from == start)
                    {
                        a[k] = held;
                        break;
                    }
                    a[k] = a[from];
                    k = from;
                }
            }
        });
    }

private:
    FluidArrayUse use_;

    // fn(array, value of a new entry) for every per-particle array in use: one list, so that
    // adding, removing and reordering cannot miss one
    template<class Fn>
    void forEachArray(Fn&& fn)
    {
        const Vec<D> zero = Vec<D>::Zero();
        fn(x, zero);
        fn(v, zero);
        fn(rho, 0.0);
        fn(p, 0.0);
        fn(mass, 0.0);
        fn(kind, Kind::fluid);
        fn(id, 0L);
        fn(dvdt, VecF<D>::Zero().eval());
        fn(drhodt, 0.0f);
        fn(isolated, char(0));
        fn(x0, zero);
        fn(v0, zero);
        fn(rho0, 0.0);
        forEachOptional([&](auto& a, const auto& fill, bool used) {
            if (used) fn(a, fill);
        });
    }

    template<class Fn>
    void forEachOptional(Fn&& fn)
    {
        fn(drhodtDiffusion, 0.0f, use_.lagged);
        fn(drhodtWall, 0.0f, use_.lagged);
        fn(diffusion0, 0.0f, use_.lagged);
        fn(soilShepard, 0.0, use_.soil);
        fn(porosity, 1.0, use_.soil);
        fn(dragLinear, 0.0, use_.soil);
        fn(dragQuadratic, 0.0, use_.soil);
        fn(drag, VecF<D>::Zero().eval(), use_.soil);
        fn(dragDeviator, Deviator<D>::Zero().eval(), use_.anisotropic);
        fn(waterFraction, 1.0, use_.pore);
        fn(h, 0.0, use_.pore);
        fn(shiftGradC, VecF<D>::Zero().eval(), use_.shifting);
        fn(shiftDivR, 0.0f, use_.shifting);
        fn(shiftGradRho, VecF<D>::Zero().eval(), use_.shifting);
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
    // pore water only (FluidArrayUse::pore): the water fraction and smoothing length of the water
    // each dummy stands in for, from the water it sees (walls/WallPressure.H); empty otherwise
    std::vector<double> waterFraction, h;
    std::size_t size() const { return x.size(); }
};

template<int D>
struct SoilParticles
{
    std::vector<Vec<D>> x;
    std::vector<double> mass;
    std::vector<double> volume;            // m_j / rho_j: the mixture volume the particle stands for
    std::vector<double> porosity;          // 1 - soil volume fraction
    std::vector<double> dragLinear;        // mu / k  [kg/(m^3 s)]; bedded: the isotropic part of mu k^-1
    std::vector<double> dragQuadratic;     // beta    [1/m]
    std::vector<Deviator<D>> dragDeviator; // the traceless part of mu k^-1; empty unless a zone is bedded
    std::vector<int> zone;
    std::vector<long> id;
    std::size_t size() const { return x.size(); }
};

} // namespace seep
