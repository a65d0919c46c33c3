/*---------------------------------------------------------------------------*\
Description
    SPH interpolation of the water's fields at an arbitrary point over fluid (and buffer)
    particles together with the dummy wall particles, so that a point at a wall still reads the
    wall's extrapolated pressure. Volumes are m/rho (pore water's: its volume of mixture,
    m/(phi_w rho), each water particle's kernel at its own smoothing length: SoilCoupling.H). A
    point sees what a particle there would see: nothing through a thin wall, the thin walls'
    dummies of its side (walls/ThinWalls.H).

    First order (linear moving least squares with the weights w_j = V_j W(x - x_j)): p and U are
    the values at x of the weighted least-squares planes through the particles' values, exact for
    a linear field wherever the particles span the plane. The Shepard mean sum w_j p_j / sum w_j,
    zeroth order, reads the field at the weights' centroid instead, which near a free surface lies
    below the point: 1 dp under the surface of water at rest on the lattice it reads 5.4 % of the
    local hydrostatic pressure high (tests/unit/postProcessingTests.C). Where the particles are nearly
    on a line (a sheet of water one or two rows thick: the smallest eigenvalue of their weighted
    covariance below 0.15 of the largest) the result blends into the Shepard mean, which it is
    below 0.05.
\*---------------------------------------------------------------------------*/
#pragma once

#include "RateEvaluator.H"
#include "System.H"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace seep {

template<int D>
struct PointSample
{
    double fluidShepard = 0.0; // sum_b V_b W over water particles: 1 inside the water, 0 in air
    double wallShepard = 0.0;
    double p = 0.0;
    Vec<D> U = Vec<D>::Zero();
    // Wet when the water fills at least half of the kernel volume that the wall leaves free
    // (the same 0.5 criterion as the free-surface line).
    bool wet() const { return fluidShepard >= 0.5 * (1.0 - std::min(1.0, wallShepard)); }
};

// V_j W(x - x_j) of water particle j at x, 0 beyond its support (pore water: at its own h).
template<int D>
double waterWeight(const System<D>& sys, const RateEvaluator<D>& k, std::size_t j, double r2)
{
    const auto& f = sys.fluid;
    const bool pore = sys.poreWater();
    const double reach = pore ? k.support() * f.h[j] / sys.h : k.support();
    if (r2 >= reach * reach) return 0.0;
    return f.mixtureVolume(j) * (pore ? k.W(std::sqrt(r2), f.h[j]) : k.W(std::sqrt(r2)));
}

template<int D>
double fluidShepard(const System<D>& sys, const RateEvaluator<D>& k, const Vec<D>& x)
{
    const auto& f = sys.fluid;
    const bool near = !sys.thinWalls.empty() && sys.thinWalls.near(x);
    double s = 0.0;
    sys.fluidCells.forEachCandidate(x, [&](int j) {
        if (near && sys.thinWalls.blocks(x, f.x[j])) return;
        s += waterWeight(sys, k, std::size_t(j), (x - f.x[j]).squaredNorm());
    });
    return s;
}

template<int D>
PointSample<D> samplePoint(const System<D>& sys, const RateEvaluator<D>& k, const Vec<D>& x)
{
    using Basis = Eigen::Matrix<double, D + 1, 1>;
    const double support2 = k.support() * k.support();
    PointSample<D> out;
    // the weighted sums of the least-squares fit in the basis (1, (x_j - x) / h): the moment
    // matrix and the values' moments (the first entry of each the Shepard sum's)
    Eigen::Matrix<double, D + 1, D + 1> moment = Eigen::Matrix<double, D + 1, D + 1>::Zero();
    Basis sumP = Basis::Zero();
    Eigen::Matrix<double, D + 1, D> sumU = Eigen::Matrix<double, D + 1, D>::Zero();
    const double invH = 1.0 / sys.h;
    const auto add = [&](double w, const Vec<D>& xj, double p, const Vec<D>& v) {
        Basis b;
        b[0] = 1.0;
        b.template tail<D>() = (xj - x) * invH;
        moment.noalias() += w * b * b.transpose();
        sumP += (w * p) * b;
        sumU.noalias() += w * b * v.transpose();
    };
    const auto& f = sys.fluid;
    const ThinWalls<D>& t = sys.thinWalls;
    const bool near = !t.empty() && t.near(x);
    sys.fluidCells.forEachCandidate(x, [&](int j) {
        if (near && t.blocks(x, f.x[j])) return;
        const double VW = waterWeight(sys, k, std::size_t(j), (x - f.x[j]).squaredNorm());
        if (VW == 0.0) return;
        out.fluidShepard += VW;
        add(VW, f.x[j], f.p[j], f.v[j]);
    });
    const auto addWall = [&](const WallParticles<D>& w, int j, bool seen) {
        const double r2 = (x - w.x[j]).squaredNorm();
        if (r2 >= support2 || !seen) return;
        const double VW = w.mass[j] / w.rho[j] * k.W(std::sqrt(r2));
        out.wallShepard += VW;
        add(VW, w.x[j], w.p[j], w.v[j]);
    };
    sys.wallCells.forEachCandidate(
        x, [&](int j) { addWall(sys.wall, j, !(near && t.blocks(x, sys.wall.x[std::size_t(j)]))); });

    const double total = moment(0, 0);
    if (!(out.wet() && total > 0.0)) return out;
    const double shepardP = sumP[0] / total;
    const Vec<D> shepardU = sumU.row(0).transpose() / total;
    out.p = shepardP;
    out.U = shepardU;
    // how well the particles span the plane: the weighted covariance of their positions
    const Vec<D> mean = moment.col(0).template tail<D>() / total;
    const Eigen::Matrix<double, D, D> cov = moment.template bottomRightCorner<D, D>() / total - mean * mean.transpose();
    const Vec<D> eig =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>>(cov, Eigen::EigenvaluesOnly).eigenvalues();
    const double spread = eig[D - 1] > 0.0 ? eig[0] / eig[D - 1] : 0.0;
    const double linear = std::clamp((spread - 0.05) / 0.1, 0.0, 1.0);
    if (linear == 0.0) return out;
    // the fit's value at x: the first row of the moment's inverse applied to the values' moments
    const Basis row = moment.ldlt().solve(Basis::Unit(0));
    out.p = shepardP + linear * (row.dot(sumP) - shepardP);
    out.U = shepardU + linear * ((sumU.transpose() * row) - shepardU);
    return out;
}

} // namespace seep
