/*---------------------------------------------------------------------------*\
Description
    Tait equation of state, paper eq. (5): p = B ((rho/rho0)^gamma - 1), B = rho0 c0^2 / gamma.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cmath>

namespace seep {

struct TaitEquationOfState
{
    double rho0 = 1000.0;
    double c0 = 100.0;
    double gamma = 7.0;

    double B() const { return rho0 * c0 * c0 / gamma; }
    double pressure(double rho) const
    {
        const double x = rho / rho0;
        if (gamma == 7.0) // water's exponent, without pow (a per-particle cost each evaluation)
        {
            const double x3 = x * x * x;
            return B() * (x3 * x3 * x - 1.0);
        }
        return B() * (std::pow(x, gamma) - 1.0);
    }
    double density(double p) const { return rho0 * std::pow(1.0 + p / B(), 1.0 / gamma); }
    // c^2 = dp/drho = c0^2 (rho/rho0)^(gamma-1)
    double soundSpeed(double rho) const
    {
        const double x = rho / rho0;
        return gamma == 7.0 ? c0 * x * x * x : c0 * std::pow(x, 0.5 * (gamma - 1.0));
    }
    // The specific enthalpy e = int dp/rho from rho0 (zero at p = 0): c0^2 (x^(gamma-1) - 1) /
    // (gamma - 1) with x = rho/rho0, c0^2 ln x for gamma = 1. In water at rest grad e = grad p /
    // rho = g, so e is linear in position, e(x_b) = e(x_a) + g.(x_b - x_a), exactly for any c0,
    // where the pressure is not (p'' = rho g^2 / c^2)
    double enthalpy(double rho) const
    {
        const double x = rho / rho0;
        if (gamma == 1.0) return c0 * c0 * std::log(x);
        const double xg = gamma == 7.0 ? x * x * x * x * x * x : std::pow(x, gamma - 1.0);
        return c0 * c0 * (xg - 1.0) / (gamma - 1.0);
    }
    // Its inverse; 0 (a vacuum) at or below e = -c0^2 / (gamma - 1)
    double densityOfEnthalpy(double e) const
    {
        if (gamma == 1.0) return rho0 * std::exp(e / (c0 * c0));
        const double y = 1.0 + (gamma - 1.0) * e / (c0 * c0);
        return y > 0.0 ? rho0 * std::pow(y, 1.0 / (gamma - 1.0)) : 0.0;
    }
    // The density at rest at a point gDotDx = g.(x_b - x_a) from one of density rho (the
    // hydrostatic continuation: gDotDx > 0 below); 0 where that is a vacuum
    double continuedDensity(double rho, double gDotDx) const
    {
        return gDotDx == 0.0 ? rho : densityOfEnthalpy(enthalpy(rho) + gDotDx);
    }
    // The enthalpy of a particle whose p is the equation of state's, in a pair loop: its
    // constants computed once; from p and 1/rho without a power (c^2 = gamma (p + B) / rho), the
    // logarithm for gamma = 1. Equal to enthalpy(rho).
    struct EnthalpyOfState
    {
        double factor, B, offset, c02, invRho0;
        bool isothermal;
        double operator()(double p, double rho, double invRho) const
        {
            return isothermal ? c02 * std::log(rho * invRho0) : factor * (p + B) * invRho - offset;
        }
    };
    EnthalpyOfState enthalpyOfState() const
    {
        const bool isothermal = gamma == 1.0;
        return {isothermal ? 0.0 : gamma / (gamma - 1.0),
                B(),
                isothermal ? 0.0 : c0 * c0 / (gamma - 1.0),
                c0 * c0,
                1.0 / rho0,
                isothermal};
    }
    // Density of water at rest at depth (level - y) below a free surface, |g| = gravity.
    double hydrostaticDensity(double depth, double gravity) const { return density(rho0 * gravity * depth); }
};

} // namespace seep
