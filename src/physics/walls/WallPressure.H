/*---------------------------------------------------------------------------*\
Description
    Dummy-wall state from the surrounding fluid (Adami, Hu and Adams 2012, eq. 27 with a fixed
    wall), each water particle's state continued hydrostatically to the dummy and Shepard-averaged.
    Adami continue the pressure to first order, p_f + rho_f g.(x_w - x_f); that is exact only where
    p is linear, and at rest it is not (p'' = rho g^2 / c^2): a dummy reads low by p'' <dy^2> / 2
    (about 1 Pa 1 m deep at c0 = 20 m/s), and beside a thin wall, whose images carry their
    particle's state continued exactly (rates/NeighbourSets.H), the water saw another wall than
    beside a dummy wall. The specific enthalpy e = c^2 / (gamma - 1) is linear at rest
    (EquationOfState.H), so it is what is continued:
      e_w = sum_f (e(rho_f) + g.(x_w - x_f)) W_wf / sum_f W_wf,  rho_w = e^-1(e_w),  p_w = EOS(rho_w)
    (the same as Adami's to first order in g dx / c^2), and the no-slip velocity the viscous term
    sees: v_w' = 2 v_w - sum_f v_f W_wf / sum_f W_wf.
    Negative wall pressure is cut to zero (and the density to rho0) so that a free surface does
    not stick to the wall.
    A dummy sums only the water it sees: none through a thin wall (walls/ThinWalls.H).
    Pore water (soil/SoilCoupling.H): each water particle weighs with its own smoothing length,
    and the dummy takes the
    water fraction phi_w and the smoothing length of the water it sees, averaged alike: a dummy
    stands in for the water beside it, in the soil as in free water (rates/NeighbourSets.H gives
    it that water's partial mass and density in the pairs).
\*---------------------------------------------------------------------------*/
#pragma once

#include "System.H"

namespace seep {

namespace detail {

// The state of the dummies `w` from the water each sees: sees(i, j) says whether dummy i sees
// water particle j (thin walls cut sight: walls/ThinWalls.H).
template<bool Pore, int D, class Kernel, class Sees>
void updateDummies(WallParticles<D>& w, const System<D>& sys, const Kernel& kernel, Sees&& sees)
{
    const auto& f = sys.fluid;
    const double support2 = kernel.support() * kernel.support();
    const auto& eos = sys.constants.eos;
    const Vec<D> g = sys.g;
    const long n = long(w.size());

#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        double sumW = 0.0, sumEW = 0.0;
        [[maybe_unused]] double sumPhiW = 0.0, sumHW = 0.0;
        Vec<D> sumVW = Vec<D>::Zero();
        const Vec<D> xi = w.x[i];
        sys.fluidCells.forEachCandidate(xi, [&](int j) {
            const Vec<D> r = xi - f.x[j];
            const double r2 = r.squaredNorm();
            double W;
            if constexpr (Pore)
            {
                const double hRatio = f.h[std::size_t(j)] * kernel.invH;
                if (r2 >= support2 * hRatio * hRatio) return;
                if (!sees(std::size_t(i), j)) return;
                W = kernel.W(std::sqrt(r2), kernel.invH / hRatio);
                sumPhiW += f.waterFraction[std::size_t(j)] * W;
                sumHW += f.h[std::size_t(j)] * W;
            }
            else
            {
                if (r2 >= support2) return;
                if (!sees(std::size_t(i), j)) return;
                W = kernel.W(std::sqrt(r2));
            }
            sumW += W;
            sumEW += (eos.enthalpy(f.rho[j]) + g.dot(r)) * W;
            sumVW += f.v[j] * W;
        });
        if (sumW > 0.0)
        {
            const double e = sumEW / sumW;
            w.rho[i] = e > 0.0 ? eos.densityOfEnthalpy(e) : eos.rho0; // p > 0, else p = 0
            w.p[i] = e > 0.0 ? eos.pressure(w.rho[i]) : 0.0;
            w.vNoSlip[i] = 2.0 * w.v[i] - sumVW / sumW;
            if constexpr (Pore)
            {
                w.waterFraction[i] = sumPhiW / sumW;
                w.h[i] = sumHW / sumW;
            }
        }
        else
        {
            w.p[i] = 0.0;
            w.rho[i] = eos.rho0;
            w.vNoSlip[i] = w.v[i];
            if constexpr (Pore)
            {
                w.waterFraction[i] = 1.0;
                w.h[i] = sys.h;
            }
        }
    }
}

template<int D, class Kernel, class Sees>
void updateDummies(WallParticles<D>& w, const System<D>& sys, const Kernel& kernel, Sees&& sees)
{
    if (sys.poreWater())
    {
        w.waterFraction.resize(w.size(), 1.0);
        w.h.resize(w.size(), sys.h);
        updateDummies<true>(w, sys, kernel, sees);
    }
    else
        updateDummies<false>(w, sys, kernel, sees);
}

} // namespace detail

// The dummy walls' state, each dummy from the water it sees.
template<int D, class Kernel>
void updateWallState(System<D>& sys, const Kernel& kernel)
{
    const ThinWalls<D>& t = sys.thinWalls;
    if (t.empty())
    {
        detail::updateDummies(sys.wall, sys, kernel, [](std::size_t, int) { return true; });
        return;
    }
    const auto& f = sys.fluid;
    detail::updateDummies(sys.wall, sys, kernel, [&](std::size_t i, int j) {
        return !(t.wallNear[i] && t.fluidNear[std::size_t(j)] && t.blocks(sys.wall.x[i], f.x[std::size_t(j)]));
    });
}

} // namespace seep
