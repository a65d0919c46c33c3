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
    // Density of water at rest at depth (level - y) below a free surface, |g| = gravity.
    double hydrostaticDensity(double depth, double gravity) const { return density(rho0 * gravity * depth); }
};

} // namespace seep
