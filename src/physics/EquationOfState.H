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
    // The specific enthalpy e = int dp/rho = c^2 / (gamma - 1) (from rho = 0): in water at rest
    // grad e = grad p / rho = g, so e is linear in position, e(x_b) = e(x_a) + g.(x_b - x_a),
    // exactly for any c0, where the pressure is not (p'' = rho g^2 / c^2)
    double enthalpy(double rho) const
    {
        const double x = rho / rho0;
        const double c2 = gamma == 7.0 ? c0 * c0 * x * x * x * x * x * x : c0 * c0 * std::pow(x, gamma - 1.0);
        return c2 / (gamma - 1.0);
    }
    // The same from the pressure and density of a particle whose p is the equation of state's:
    // c^2 = gamma (p + B) / rho (no power), e = gamma / (gamma - 1) (p + B) / rho
    double enthalpyOfPressure(double p, double invRho) const { return gamma / (gamma - 1.0) * (p + B()) * invRho; }
    // Its inverse (e > 0)
    double densityOfEnthalpy(double e) const
    {
        return rho0 * std::pow((gamma - 1.0) * e / (c0 * c0), 1.0 / (gamma - 1.0));
    }
    // The density at rest at a point gDotDx = g.(x_b - x_a) from one of density rho (the
    // hydrostatic continuation: gDotDx > 0 below); at most a vacuum above
    double continuedDensity(double rho, double gDotDx) const
    {
        if (gDotDx == 0.0) return rho;
        const double e = enthalpy(rho) + gDotDx;
        return e > 0.0 ? densityOfEnthalpy(e) : 0.0;
    }
    // Density of water at rest at depth (level - y) below a free surface, |g| = gravity.
    double hydrostaticDensity(double depth, double gravity) const { return density(rho0 * gravity * depth); }
};

} // namespace seep
