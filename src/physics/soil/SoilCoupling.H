/*---------------------------------------------------------------------------*\
Description
    What the fluid needs from the fixed soil (docs/model.md section 2):
      S_a   = sum_j V_j W_aj / (1 - sum_w V_w W_aw) soil Shepard sum (1 inside, 0 outside the soil)
      phi_a = sum_j V_j phi_j W_aj / S_a            porosity, paper eq. (17); 1 where S_a = 0
      and the drag coefficients mu/k and beta interpolated the same way, so that the drag
      acceleration, paper eq. (15) third sum with fixed soil, is  -S_a (mu/(k rho_a) + beta |v_a|) v_a.
    In a uniform soil the interpolated coefficients equal those of eq. (16) at phi_a; where zones
    meet, interpolating the coefficients keeps each zone's own law (the paper is silent there).
    The denominator completes the sum beside walls (w: the dummy wall particles, V_w = m_w/rho0):
    without it the first rows of water on a base or along a conduit's wall see the part of their
    kernel that lies in the wall as soil-free, S = 0.82 one row (dp/2) from a flat wall with
    Wendland C6 at h = 1.5 dp, and flow along the wall in a spurious skin of 18 % less drag. The
    wall's share is taken as standing for the soil the water sees beside it; in free water (no
    soil in reach) nothing changes, and where a soil's face meets a wall the completed sum falls
    across the face as it does away from the wall. A drain (blocks/DrainBlock.C, System::drainX)
    completes it the same way: the soil reaches the drain's face, and the water leaving it there
    has met its full drag up to the face. Uncompleted, the sum fell across the face, and the drag
    of the fringe outside it was lost with the water the drain takes: the soil's resistance short
    by the kernel's mean reach past a face, 0.25 dp for Wendland C6 at h = 1.5 dp (a 1 m column on
    a drain at dp 0.05 m: its pressure flat over the last rows, the pressure line's zero 0.025 m
    above the face; tests/integration/drainTest.C). The porosity and coefficients are averages
    over the soil and need no completion. A sheet pile (walls/ThinWalls.H) hides no soil.

    A bedded soil (DragLaw.H: beddedLinearDrag) has the linear coefficient mu k^-1 = m I + T, T
    traceless: dragLinear carries m (mu/k where the soil is isotropic) and, where a zone is bedded
    (FluidParticles::use().anisotropic), dragDeviator carries T's components, interpolated with
    the same weights (a Shepard average of symmetric positive definite tensors is one). The drag
    is then -Lambda_a v_a with the decay tensor
      Lambda_a = lambda_a I + T_a,  lambda_a = S_a (m_a/rho_a + beta_a |v_a|),  T_a = S_a Dev_a / rho_a
    (dragRate, dragDeviatorRate); the quadratic term is isotropic. Without a bedded zone the
    deviator arrays are not allocated and no loop reads them.

    Pore water (constant/porousProperties `waterInSoil pore`, docs/model.md section 1): the water
    fills the pores and moves at the pore velocity v. Each water particle (buffers too) also gets
      phi_w,a = 1 - min(S_a, 1) (1 - phi_a)   its volume fraction of the mixture
      h_a = h max(1, m_a / (phi_w,a rho0 dp^D))^(1/D), at most hMax   its smoothing length
    (the spacing of its own pore space: water from free water spreads to dp phi^(-1/D) in the
    soil, water filled on the soil's lattice keeps dp), and the drag law's Darcy velocity is
    q = phi_w v, so the coefficients the water sees are phi_w mu/k and phi_w^2 beta (and phi_w
    times a bedded soil's deviator). The soil's sums keep the case's h: the soil is on the lattice.
\*---------------------------------------------------------------------------*/
#pragma once

#include "System.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace seep {

// The smoothing length of pore water: that of its own rest volume m/(phi_w rho0), the lattice
// spacing's h where that is smaller (water from the soil's lattice that left the soil keeps the
// time step and the neighbours of free water), hMax at most (the neighbour grids' reach).
inline double poreSmoothingLength(double h, double hMaxOverH, double restVolumeOverDpD, int D)
{
    const double ratio = std::max(1.0, restVolumeOverDpD);
    return h * std::min(hMaxOverH, D == 2 ? std::sqrt(ratio) : std::cbrt(ratio));
}

// The largest smoothing length of pore water over the case's h: that of water from free water
// (mass rho0 dp^D) in the least porous zone, porosity^(-1/D) (2-D).
inline double poreSmoothingRatio(double leastPorosity) { return 1.0 / std::sqrt(leastPorosity); }

// Drag decay rate lambda_a = S_a (mu/(k rho_a) + beta |v_a|): dv_a/dt = ... - lambda_a v_a
// (pore water: with the coefficients the water sees, interpolateSoil)
// (in a bedded soil the isotropic part of the decay tensor, mu/k then the isotropic part m_a).
template<int D>
inline double dragRate(const FluidParticles<D>& f, std::size_t i)
{
    return f.soilShepard[i] * (f.dragLinear[i] / f.rho[i] + f.dragQuadratic[i] * f.v[i].norm());
}

// The traceless part of the decay tensor, T_a = S_a Dev_a / rho_a (use().anisotropic only).
template<int D>
inline Deviator<D> dragDeviatorRate(const FluidParticles<D>& f, std::size_t i)
{
    return (f.soilShepard[i] / f.rho[i]) * f.dragDeviator[i];
}

// T u for the traceless symmetric T of components t: in 2-D T = (t_xx t_xy; t_xy -t_xx).
template<int D>
inline Vec<D> deviatorTimes(const Deviator<D>& t, const Vec<D>& u)
{
    static_assert(D == 2, "the bedded soil's drag tensor is written for 2-D");
    return Vec<D>(t[0] * u[0] + t[1] * u[1], t[1] * u[0] - t[0] * u[1]);
}

// The drag's deceleration Lambda_a v_a (dv_a/dt = ... - Lambda_a v_a).
template<int D>
inline Vec<D> dragDeceleration(const FluidParticles<D>& f, std::size_t i)
{
    if (!f.use().anisotropic) return dragRate(f, i) * f.v[i];
    return dragRate(f, i) * f.v[i] + deviatorTimes(dragDeviatorRate(f, i), f.v[i]);
}

namespace detail {

// The largest share of a kernel that walls are taken to fill: water is kept out of walls
// (walls/WallContact.H), so a particle on a flat wall's face has about half its kernel in it and
// one in a right-angled corner three quarters; the bound keeps the completion finite for a
// particle pressed closer than that.
constexpr double maxWallShare = 0.75;

// What the soil shows a point x (the description above): S, the porosity and the drag
// coefficients; in free water S = 0, porosity 1, no drag.
template<int D>
struct SoilSample
{
    double shepard = 0.0, porosity = 1.0, linear = 0.0, quadratic = 0.0;
    Deviator<D> deviator = Deviator<D>::Zero();

    // The water's volume fraction of the mixture: 1 - S (1 - porosity), S taken at most 1.
    double waterFraction() const { return 1.0 - std::min(shepard, 1.0) * (1.0 - porosity); }
};

template<bool Bedded, int D, class Kernel>
SoilSample<D> sampleSoil(const System<D>& sys, const Kernel& kernel, const Vec<D>& x)
{
    const auto& s = sys.soil;
    const double support2 = kernel.support() * kernel.support();
    double S = 0.0, sumPhi = 0.0, sumLin = 0.0, sumQuad = 0.0;
    [[maybe_unused]] Deviator<D> sumDev = Deviator<D>::Zero();
    sys.soilCells.forEachCandidate(x, [&](int j) {
        const double r2 = (x - s.x[j]).squaredNorm();
        if (r2 >= support2) return;
        const double VW = s.volume[j] * kernel.W(std::sqrt(r2));
        S += VW;
        sumPhi += s.porosity[j] * VW;
        sumLin += s.dragLinear[j] * VW;
        sumQuad += s.dragQuadratic[j] * VW;
        if constexpr (Bedded) sumDev += s.dragDeviator[j] * VW;
    });
    SoilSample<D> out;
    if (!(S > 0.0)) return out;
    // the walls' and drains' share of the kernel, completed by the soil that the water beside
    // them sees: S / (1 - sum_w V_w W_aw) (the description above); sum_j c_j W_aj over fixed points
    const auto kernelSum = [&](const auto& cells, const std::vector<Vec<D>>& points, auto c) {
        double sum = 0.0;
        cells.forEachCandidate(x, [&](int j) {
            const double r2 = (x - points[std::size_t(j)]).squaredNorm();
            if (r2 < support2) sum += c(std::size_t(j)) * kernel.W(std::sqrt(r2));
        });
        return sum;
    };
    // a wall particle's volume: its mass of water at rho0
    double wallShare =
        kernelSum(sys.wallCells, sys.wall.x, [&](std::size_t j) { return sys.wall.mass[j]; }) / sys.constants.eos.rho0;
    // a drain's lattice point: dp^D
    if (!sys.drainX.empty())
        wallShare += kernelSum(sys.drainCells, sys.drainX, [](std::size_t) { return 1.0; }) * std::pow(sys.dp, D);
    out.shepard = S / (1.0 - std::min(wallShare, maxWallShare));
    out.porosity = sumPhi / S;
    out.linear = sumLin / S;
    out.quadratic = sumQuad / S;
    if constexpr (Bedded) out.deviator = sumDev / S;
    return out;
}

template<bool Bedded, bool Pore, int D, class Kernel>
void interpolateSoilOver(System<D>& sys, const Kernel& kernel)
{
    auto& f = sys.fluid;
    const long n = long(f.size());
    [[maybe_unused]] const double dpD = std::pow(sys.dp, D), rho0 = sys.constants.eos.rho0;

#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        // pore water: buffers too, whose partial density and kernel the water's pairs read
        if (f.kind[i] != Kind::fluid) f.drag[i] = VecF<D>::Zero();
        if (f.kind[i] != Kind::fluid && !Pore) continue;
        const SoilSample<D> s = sampleSoil<Bedded>(sys, kernel, f.x[i]);
        f.soilShepard[i] = s.shepard;
        f.porosity[i] = s.porosity;
        // the drag law's Darcy velocity is q = phi_w v for pore water at the pore velocity v:
        // (mu/k) q / rho + beta |q| q = phi_w (mu/k) v / rho + phi_w^2 beta |v| v
        [[maybe_unused]] double phiW = 1.0;
        if constexpr (Pore)
        {
            phiW = s.waterFraction();
            f.waterFraction[i] = phiW;
            f.h[i] = poreSmoothingLength(sys.h, sys.hMaxOverH, f.mass[i] / (phiW * rho0 * dpD), D);
        }
        f.dragLinear[i] = phiW * s.linear;
        f.dragQuadratic[i] = phiW * phiW * s.quadratic;
        if constexpr (Bedded) f.dragDeviator[i] = phiW * s.deviator;
        if (f.kind[i] == Kind::fluid) f.drag[i] = dragDeceleration(f, std::size_t(i)).template cast<float>();
    }
}

} // namespace detail

template<int D, class Kernel>
void interpolateSoil(System<D>& sys, const Kernel& kernel)
{
    const auto& f = sys.fluid;
    if (!f.use().soil)
        throw std::logic_error("interpolateSoil: the water's soil arrays are not in use (FluidParticles::use)");
    const bool bedded = !sys.soil.dragDeviator.empty();
    if (bedded != f.use().anisotropic || (bedded && sys.soil.dragDeviator.size() != sys.soil.size()))
        throw std::logic_error("interpolateSoil: the water's anisotropic arrays (FluidParticles::use) do not match "
                               "the soil's dragDeviator");
    const auto over = [&](auto beddedTag, auto poreTag) {
        detail::interpolateSoilOver<decltype(beddedTag)::value, decltype(poreTag)::value>(sys, kernel);
    };
    using yes = std::true_type;
    using no = std::false_type;
    if (f.use().pore)
        bedded ? over(yes{}, yes{}) : over(no{}, yes{});
    else
        bedded ? over(yes{}, no{}) : over(no{}, no{});
}

template<int D>
void addDrag(System<D>& sys)
{
    auto& f = sys.fluid;
    const long n = long(f.size());
    if (f.use().anisotropic)
    {
#pragma omp parallel for schedule(static)
        for (long i = 0; i < n; ++i)
            if (f.kind[i] == Kind::fluid)
                f.dvdt[i] =
                    (f.dvdt[i].template cast<double>() - dragDeceleration(f, std::size_t(i))).template cast<float>();
        return;
    }
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
        if (f.kind[i] == Kind::fluid)
            f.dvdt[i] =
                (f.dvdt[i].template cast<double>() - dragRate(f, std::size_t(i)) * f.v[i]).template cast<float>();
}

} // namespace seep
