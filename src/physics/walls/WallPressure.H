/*---------------------------------------------------------------------------*\
Description
    Dummy-wall state from the surrounding fluid (Adami, Hu and Adams 2012, eq. 27 with a fixed wall):
      p_w = (sum_f p_f W_wf + g . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf,  rho_w = EOS^-1(p_w)
    and the no-slip velocity the viscous term sees: v_w' = 2 v_w - sum_f v_f W_wf / sum_f W_wf.
    Negative wall pressure is cut to zero so that a free surface does not stick to the wall.
\*---------------------------------------------------------------------------*/
#pragma once

#include "System.H"

namespace seep {

template<int D, class Kernel>
void updateWallState(System<D>& sys, const Kernel& kernel)
{
    auto& w = sys.wall;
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

} // namespace seep
