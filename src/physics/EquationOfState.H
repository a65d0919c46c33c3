// Tait equation of state, paper eq. (5): p = B ((rho/rho0)^gamma - 1), B = rho0 c0^2 / gamma.
#pragma once

#include <cmath>

namespace seep {

struct TaitEquationOfState
{
    double rho0 = 1000.0;
    double c0 = 100.0;
    double gamma = 7.0;

    double B() const { return rho0 * c0 * c0 / gamma; }
    double pressure(double rho) const { return B() * (std::pow(rho / rho0, gamma) - 1.0); }
    double density(double p) const { return rho0 * std::pow(1.0 + p / B(), 1.0 / gamma); }
    // c^2 = dp/drho = c0^2 (rho/rho0)^(gamma-1)
    double soundSpeed(double rho) const { return c0 * std::pow(rho / rho0, 0.5 * (gamma - 1.0)); }
    // Density of water at rest at depth (level - y) below a free surface, |g| = gravity.
    double hydrostaticDensity(double depth, double gravity) const
    {
        return density(rho0 * gravity * depth);
    }
};

} // namespace seep
