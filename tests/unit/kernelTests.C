// Kernels: normalisation (integral of W over the support is 1), gradient (F r equals dW/dr by
// finite differences), compact support, in 2-D and 3-D.
#include "Kernel.H"

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include <cmath>

using namespace seep;

namespace {

// Integral of W over the plane (2-D) or space (3-D) by the midpoint rule in r; the kernels are
// smooth polynomials, so 20000 intervals give the integral to about 1e-9.
template<class K, int D>
double integral(const K& k)
{
    const int n = 20000;
    const double R = k.support(), dr = R / n;
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
    {
        const double r = (i + 0.5) * dr;
        sum += k.W(r) * (D == 2 ? 2.0 * pi * r : 4.0 * pi * r * r) * dr;
    }
    return sum;
}

template<class K>
void checkGradient(const K& k)
{
    for (double q = 0.05; q < 2.0; q += 0.0975)
    {
        const double r = q * k.h, e = 1e-6 * k.h;
        const double dWdr = (k.W(r + e) - k.W(r - e)) / (2.0 * e);
        // relative to the largest slope, central differences are accurate to ~1e-9
        EXPECT_NEAR(k.F(r) * r, dWdr, 1e-6 * std::abs(k.F(0.5 * k.h) * k.h)) << K::name << " q = " << q;
    }
}

template<class K>
void checkSupport(const K& k)
{
    EXPECT_DOUBLE_EQ(k.support(), 2.0 * k.h);
    EXPECT_EQ(k.W(2.0 * k.h), 0.0);
    EXPECT_EQ(k.W(2.5 * k.h), 0.0);
    EXPECT_EQ(k.F(2.0 * k.h), 0.0);
    EXPECT_GT(k.W(1.99 * k.h), 0.0);
    EXPECT_LT(k.F(1.0 * k.h), 0.0); // W decreases with r
}

} // namespace

TEST(Kernel, WendlandC6IsNormalised)
{
    EXPECT_NEAR((integral<WendlandC6<2>, 2>(WendlandC6<2>(0.13))), 1.0, 1e-8);
    EXPECT_NEAR((integral<WendlandC6<3>, 3>(WendlandC6<3>(0.7))), 1.0, 1e-8);
}

TEST(Kernel, WendlandC2IsNormalised)
{
    EXPECT_NEAR((integral<WendlandC2<2>, 2>(WendlandC2<2>(0.13))), 1.0, 1e-8);
    EXPECT_NEAR((integral<WendlandC2<3>, 3>(WendlandC2<3>(0.7))), 1.0, 1e-8);
}

TEST(Kernel, CubicSplineIsNormalised)
{
    EXPECT_NEAR((integral<CubicSpline<2>, 2>(CubicSpline<2>(0.13))), 1.0, 1e-8);
    EXPECT_NEAR((integral<CubicSpline<3>, 3>(CubicSpline<3>(0.7))), 1.0, 1e-8);
}

TEST(Kernel, GradientMatchesFiniteDifferences)
{
    checkGradient(WendlandC6<2>(0.2));
    checkGradient(WendlandC2<2>(0.2));
    checkGradient(CubicSpline<2>(0.2));
    checkGradient(WendlandC6<3>(0.2));
}

TEST(Kernel, CompactSupport)
{
    checkSupport(WendlandC6<2>(0.3));
    checkSupport(WendlandC2<2>(0.3));
    checkSupport(CubicSpline<2>(0.3));
    checkSupport(WendlandC6<3>(0.3));
}

namespace {

// W(r, 1/hp) and F(r, 1/hp) are the kernel at hp: those of the kernel built with h = hp.
template<class K>
void checkAtOtherLength(double h, double hp)
{
    const K k(h), kp(hp);
    for (double q : {0.0, 0.3, 0.9, 1.0, 1.4, 1.99, 2.0, 2.3})
    {
        const double r = q * hp;
        EXPECT_NEAR(k.W(r, 1.0 / hp), kp.W(r), 1e-12 * kp.W(0.0)) << K::name << " q = " << q;
        EXPECT_NEAR(k.F(r, 1.0 / hp), kp.F(r), 1e-12 * std::abs(kp.F(0.5 * hp))) << K::name << " q = " << q;
    }
}

} // namespace

TEST(Kernel, AtAnotherSmoothingLengthItIsThatLengthsKernel)
{
    checkAtOtherLength<WendlandC6<2>>(0.15, 0.212);
    checkAtOtherLength<WendlandC6<2>>(0.15, 0.15);
    checkAtOtherLength<WendlandC2<2>>(0.15, 0.2);
    checkAtOtherLength<CubicSpline<2>>(0.15, 0.2);
    checkAtOtherLength<WendlandC6<3>>(0.15, 0.2);
}

TEST(Kernel, WendlandC6MatchesPaperEquation10)
{
    // eq. (10) with alpha_2 = 39/(14 pi h^2): W(q = 1) = alpha (1/2)^8 (1 + 4 + 25/4 + 4)
    const double h = 0.1;
    const WendlandC6<2> k(h);
    const double alpha = 39.0 / (14.0 * pi * h * h);
    EXPECT_NEAR(k.W(h), alpha * std::pow(0.5, 8) * 15.25, 1e-12 * alpha);
    EXPECT_NEAR(k.W(0.0), alpha, 1e-12 * alpha);
}

TEST(Kernel, LatticeSumIsCloseToOne)
{
    // Shepard sum of a square lattice of spacing dp with h = 1.5 dp. The lattice sum differs
    // from the integral (= 1) by the discretisation error of the kernel on the lattice, measured
    // 0.32 % for Wendland C6 at h/dp = 1.5; bounded here at 0.5 %: the solver's lattice-based
    // wetness criteria (Shepard 0.5) rely on it being far below that.
    const double dp = 0.1, h = 1.5 * dp;
    const WendlandC6<2> k(h);
    double s = 0.0;
    for (int i = -5; i <= 5; ++i)
        for (int j = -5; j <= 5; ++j) s += dp * dp * k.W(dp * std::hypot(i, j));
    EXPECT_NEAR(s, 1.0, 5e-3);
}

// The gradient's first moment on the square lattice: 0.9906 for Wendland C6 at h = 1.5 dp (the
// figure docs/accuracy.md quotes; the lattice sum falls short of the continuous kernel's 1, so
// that SPH water at rest needs a 0.9 % steeper pressure and a head gradient drives 0.9 % less
// Darcy flow), closer to 1 the wider the kernel; normalised, the SPH gradient of a linear field,
// sum_b dp^2 (f_b - f_a) grad_a W_ab, is exact on the lattice (to round-off) in 2-D and 3-D.
TEST(Kernel, GradientNormalisedOnTheLatticeIsExactForLinearFields)
{
    const double dp = 0.1;
    EXPECT_NEAR(WendlandC6<2>(1.5 * dp).latticeFirstMoment(dp), 0.9906, 5e-5);
    EXPECT_LT(WendlandC6<2>(1.3 * dp).latticeFirstMoment(dp), WendlandC6<2>(1.5 * dp).latticeFirstMoment(dp));
    EXPECT_NEAR(WendlandC6<2>(2.0 * dp).latticeFirstMoment(dp), 1.0, 2e-3);
    const auto linearGradient = [&](const auto& k, int D) {
        const Eigen::Vector3d G(0.3, -9810.0, 2.0); // a pressure-like slope
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        const int n = int(std::ceil(k.support() / dp));
        for (int i = -n; i <= n; ++i)
            for (int j = -n; j <= n; ++j)
                for (int l = (D == 3 ? -n : 0); l <= (D == 3 ? n : 0); ++l)
                {
                    const Eigen::Vector3d rab = -dp * Eigen::Vector3d(i, j, l); // x_a - x_b, a at the origin
                    const double r = rab.norm();
                    if (r == 0.0 || r >= k.support()) continue;
                    sum += std::pow(dp, D) * G.dot(-rab) * k.F(r) * rab;
                }
        Eigen::Vector3d g = G;
        if (D == 2) g[2] = 0.0;
        return (sum - g).norm() / g.norm();
    };
    WendlandC6<2> k2(1.5 * dp);
    WendlandC6<3> k3(1.5 * dp);
    EXPECT_GT(linearGradient(k2, 2), 5e-3); // 0.94 % short before
    k2.normaliseGradientOnLattice(dp);
    k3.normaliseGradientOnLattice(dp);
    EXPECT_NEAR(k2.latticeFirstMoment(dp), 1.0, 1e-12);
    EXPECT_LT(linearGradient(k2, 2), 1e-12);
    EXPECT_LT(linearGradient(k3, 3), 1e-12);
    EXPECT_EQ(k2.W(0.05), WendlandC6<2>(1.5 * dp).W(0.05)); // the values stay
}
