/*---------------------------------------------------------------------------*\
Description
    Smoothing kernels W(r, h) with compact support r < 2h, q = r/h.
    Each kernel gives W(r) and F(r) = (dW/dr)/r, so that grad_a W_ab = F(r_ab) * (x_a - x_b)
    without dividing by r (F stays finite at r = 0), at its own h; W(r, invHp) and F(r, invHp)
    are the same at another smoothing length hp, given as 1/hp (where h varies from particle to
    particle, a pair's mean: pore water, soil/SoilCoupling.H).
\*---------------------------------------------------------------------------*/
#pragma once

#include <cmath>
#include <string>

namespace seep {

constexpr double pi = 3.14159265358979323846;

// s^D and s^(D+2): how a kernel's W and F scale when its smoothing length is divided by s.
template<int D>
constexpr double powD(double s)
{
    return D == 2 ? s * s : s * s * s;
}
template<int D>
constexpr double powD2(double s)
{
    return D == 2 ? s * s * s * s : s * s * s * s * s;
}

// What every kernel shares: its smoothing length, normalisation alpha (alphaF = alpha / h^2), and
// W and F from its shape, K::shapeW(q, alpha) and K::shapeF(q, alphaF), at h or at another hp.
template<int D, class K>
struct KernelOf
{
    double h, invH, alpha, alphaF;
    KernelOf(double h_, double alpha_) : h(h_), invH(1.0 / h_), alpha(alpha_), alphaF(alpha_ / (h_ * h_)) {}
    double support() const { return 2.0 * h; }
    double W(double r) const { return K::shapeW(r * invH, alpha); }
    double W(double r, double invHp) const { return K::shapeW(r * invHp, alpha * powD<D>(h * invHp)); }
    double F(double r) const { return K::shapeF(r * invH, alphaF); }
    double F(double r, double invHp) const { return K::shapeF(r * invHp, alphaF * powD2<D>(h * invHp)); }

    // The gradient's first moment on the square (cubic) lattice of spacing dp, the sum over its
    // points b of dp^D (x_b - x_a)_x (grad_a W_ab)_x: 1 for the continuous kernel, 0.9906 for
    // Wendland C6 at h = 1.5 dp (the lattice sum falls short of the integral).
    double latticeFirstMoment(double dp) const
    {
        const int n = int(std::ceil(support() / dp));
        double sum = 0.0;
        for (int i = -n; i <= n; ++i)
            for (int j = -n; j <= n; ++j)
                for (int k = (D == 3 ? -n : 0); k <= (D == 3 ? n : 0); ++k)
                {
                    const double x = i * dp, r = dp * std::sqrt(double(i * i + j * j + k * k));
                    if (r > 0.0 && r < support()) sum -= powD<D>(dp) * F(r) * x * x;
                }
        return sum;
    }
    // Divides the gradient by its first moment on the lattice of spacing dp, so that the SPH
    // gradient of a linear field is exact on that lattice (a pressure rising at rho0 g holds water
    // at rest up, a head gradient drives Darcy's discharge in full); the kernel's values stay.
    void normaliseGradientOnLattice(double dp) { alphaF /= latticeFirstMoment(dp); }
};

// Wendland C6, paper eq. (10): W = alpha_d (1 - q/2)^8 (1 + 4q + 25/4 q^2 + 4q^3).
// With s = q/2 this is Wendland's psi_{3,3}(s) = (1-s)^8 (32 s^3 + 25 s^2 + 8 s + 1), whose
// normalisation for support radius 2h is alpha_2 = 78/(7 pi (2h)^2), alpha_3 = 1365/(64 pi (2h)^3).
template<int D>
struct WendlandC6 : KernelOf<D, WendlandC6<D>>
{
    static constexpr const char* name = "WendlandC6";
    explicit WendlandC6(double h_)
        : KernelOf<D, WendlandC6<D>>(h_, D == 2 ? 78.0 / (28.0 * pi * h_ * h_) : 1365.0 / (512.0 * pi * h_ * h_ * h_))
    {}
    static double shapeW(double q, double a)
    {
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        const double t2 = t * t, t4 = t2 * t2;
        return a * t4 * t4 * (1.0 + q * (4.0 + q * (6.25 + 4.0 * q)));
    }
    // dW/dq = -(11/4) q (1 - q/2)^7 (2 + 7q + 8q^2)
    static double shapeF(double q, double aF)
    {
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        const double t2 = t * t, t4 = t2 * t2;
        return -2.75 * aF * t4 * t2 * t * (2.0 + q * (7.0 + 8.0 * q));
    }
};

// Wendland C2: W = alpha_d (1 - q/2)^4 (2q + 1); alpha_2 = 7/(4 pi h^2), alpha_3 = 21/(16 pi h^3).
template<int D>
struct WendlandC2 : KernelOf<D, WendlandC2<D>>
{
    static constexpr const char* name = "WendlandC2";
    explicit WendlandC2(double h_)
        : KernelOf<D, WendlandC2<D>>(h_, D == 2 ? 7.0 / (4.0 * pi * h_ * h_) : 21.0 / (16.0 * pi * h_ * h_ * h_))
    {}
    static double shapeW(double q, double a)
    {
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        const double t2 = t * t;
        return a * t2 * t2 * (2.0 * q + 1.0);
    }
    // dW/dq = -5 q (1 - q/2)^3
    static double shapeF(double q, double aF)
    {
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        return -5.0 * aF * t * t * t;
    }
};

// Cubic B-spline (Monaghan and Lattanzio 1985): alpha_2 = 10/(7 pi h^2), alpha_3 = 1/(pi h^3).
template<int D>
struct CubicSpline : KernelOf<D, CubicSpline<D>>
{
    static constexpr const char* name = "cubicSpline";
    explicit CubicSpline(double h_)
        : KernelOf<D, CubicSpline<D>>(h_, D == 2 ? 10.0 / (7.0 * pi * h_ * h_) : 1.0 / (pi * h_ * h_ * h_))
    {}
    static double shapeW(double q, double a)
    {
        if (q >= 2.0) return 0.0;
        if (q < 1.0) return a * (1.0 - q * q * (1.5 - 0.75 * q));
        const double t = 2.0 - q;
        return a * 0.25 * t * t * t;
    }
    static double shapeF(double q, double aF)
    {
        if (q >= 2.0) return 0.0;
        if (q < 1.0) return aF * (-3.0 + 2.25 * q);
        const double t = 2.0 - q;
        return -0.75 * aF * t * t / q;
    }
};

enum class KernelType { wendlandC6, wendlandC2, cubicSpline };

} // namespace seep
