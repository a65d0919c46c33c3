/*---------------------------------------------------------------------------*\
Description
    Dummy-wall state from the surrounding fluid (Adami, Hu and Adams 2012, eq. 27 with a fixed wall):
      p_w = (sum_f p_f W_wf + g . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf,  rho_w = EOS^-1(p_w)
    and the no-slip velocity the viscous term sees: v_w' = 2 v_w - sum_f v_f W_wf / sum_f W_wf.
    Negative wall pressure is cut to zero so that a free surface does not stick to the wall.
    A dummy sums only the water it sees: none through a thin wall (walls/ThinWalls.H).
\*---------------------------------------------------------------------------*/
#pragma once

#include "System.H"

namespace seep {

namespace detail {

// The state of the dummies `w` from the water each sees: sees(i, j) says whether dummy i sees
// water particle j (thin walls cut sight: walls/ThinWalls.H).
template<int D, class Kernel, class Sees>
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
        double sumW = 0.0, sumPW = 0.0, sumRhoRW = 0.0;
        Vec<D> sumVW = Vec<D>::Zero();
        const Vec<D> xi = w.x[i];
        sys.fluidCells.forEachCandidate(xi, [&](int j) {
            const Vec<D> r = xi - f.x[j];
            const double r2 = r.squaredNorm();
            if (r2 >= support2) return;
            if (!sees(std::size_t(i), j)) return;
            const double W = kernel.W(std::sqrt(r2));
            sumW += W;
            sumPW += f.p[j] * W;
            sumRhoRW += f.rho[j] * g.dot(r) * W;
            sumVW += f.v[j] * W;
        });
        if (sumW > 0.0)
        {
            const double pw = std::max(0.0, (sumPW + sumRhoRW) / sumW);
            w.p[i] = pw;
            w.rho[i] = eos.density(pw);
            w.vNoSlip[i] = 2.0 * w.v[i] - sumVW / sumW;
        }
        else
        {
            w.p[i] = 0.0;
            w.rho[i] = eos.rho0;
            w.vNoSlip[i] = w.v[i];
        }
    }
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
