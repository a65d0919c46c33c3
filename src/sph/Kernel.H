/*---------------------------------------------------------------------------*\
Description
    Smoothing kernels W(r, h) with compact support r < 2h, q = r/h.
    Each kernel gives W(r) and F(r) = (dW/dr)/r, so that grad_a W_ab = F(r_ab) * (x_a - x_b)
    without dividing by r (F stays finite at r = 0).
\*---------------------------------------------------------------------------*/
#pragma once

#include <cmath>
#include <string>

namespace seep {

constexpr double pi = 3.14159265358979323846;

// Wendland C6, paper eq. (10): W = alpha_d (1 - q/2)^8 (1 + 4q + 25/4 q^2 + 4q^3).
// With s = q/2 this is Wendland's psi_{3,3}(s) = (1-s)^8 (32 s^3 + 25 s^2 + 8 s + 1), whose
// normalisation for support radius 2h is alpha_2 = 78/(7 pi (2h)^2), alpha_3 = 1365/(64 pi (2h)^3).
template<int D>
struct WendlandC6
{
    static constexpr const char* name = "WendlandC6";
    double h, invH, alpha, alphaF; // alphaF = alpha / h^2
    explicit WendlandC6(double h_)
        : h(h_), invH(1.0 / h_), alpha(D == 2 ? 78.0 / (28.0 * pi * h * h) : 1365.0 / (512.0 * pi * h * h * h)),
          alphaF(alpha / (h * h))
    {}
    double support() const { return 2.0 * h; }
    double W(double r) const
    {
        const double q = r * invH;
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        const double t2 = t * t, t4 = t2 * t2;
        return alpha * t4 * t4 * (1.0 + q * (4.0 + q * (6.25 + 4.0 * q)));
    }
    // dW/dq = -(11/4) q (1 - q/2)^7 (2 + 7q + 8q^2)
    double F(double r) const
    {
        const double q = r * invH;
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        const double t2 = t * t, t4 = t2 * t2;
        return -2.75 * alphaF * t4 * t2 * t * (2.0 + q * (7.0 + 8.0 * q));
    }
};

// Wendland C2: W = alpha_d (1 - q/2)^4 (2q + 1); alpha_2 = 7/(4 pi h^2), alpha_3 = 21/(16 pi h^3).
template<int D>
struct WendlandC2
{
    static constexpr const char* name = "WendlandC2";
    double h, invH, alpha, alphaF; // alphaF = alpha / h^2
    explicit WendlandC2(double h_)
        : h(h_), invH(1.0 / h_), alpha(D == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h)),
          alphaF(alpha / (h * h))
    {}
    double support() const { return 2.0 * h; }
    double W(double r) const
    {
        const double q = r * invH;
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        const double t2 = t * t;
        return alpha * t2 * t2 * (2.0 * q + 1.0);
    }
    // dW/dq = -5 q (1 - q/2)^3
    double F(double r) const
    {
        const double q = r * invH;
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        return -5.0 * alphaF * t * t * t;
    }
};

// Cubic B-spline (Monaghan and Lattanzio 1985): alpha_2 = 10/(7 pi h^2), alpha_3 = 1/(pi h^3).
template<int D>
struct CubicSpline
{
    static constexpr const char* name = "cubicSpline";
    double h, invH, alpha, alphaF; // alphaF = alpha / h^2
    explicit CubicSpline(double h_)
        : h(h_), invH(1.0 / h_), alpha(D == 2 ? 10.0 / (7.0 * pi * h * h) : 1.0 / (pi * h * h * h)),
          alphaF(alpha / (h * h))
    {}
    double support() const { return 2.0 * h; }
    double W(double r) const
    {
        const double q = r * invH;
        if (q >= 2.0) return 0.0;
        if (q < 1.0) return alpha * (1.0 - q * q * (1.5 - 0.75 * q));
        const double t = 2.0 - q;
        return alpha * 0.25 * t * t * t;
    }
    double F(double r) const
    {
        const double q = r * invH;
        if (q >= 2.0) return 0.0;
        if (q < 1.0) return alphaF * (-3.0 + 2.25 * q);
        const double t = 2.0 - q;
        return -0.75 * alphaF * t * t / q;
    }
};

enum class KernelType { wendlandC6, wendlandC2, cubicSpline };

} // namespace seep
