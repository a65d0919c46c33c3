/*---------------------------------------------------------------------------*\
Description
    Drag of water through a fixed soil skeleton (paper eqs. 7, 8, 16 with the misprints
    corrected as in docs/model.md section 2). Per unit mixture volume, with q the Darcy velocity:

        -grad p + rho g = (mu/k) q + beta rho |q| q,   beta = 1.75 / (sqrt(150 k) phi^{3/2})

    so the drag acceleration of a fluid particle is  S (mu/(k rho) + beta |q|) q  (S: soil Shepard
    sum, soil/SoilCoupling.H). Eq. (7) writes sqrt(150 k n^{3/2}) and eq. (16) sqrt(k) phi^{3/2}:
    both misprints of the beta above.

    A drag law gives a zone's two coefficients mu/k and beta from its permeability and porosity;
    the laws are selected by `dragLaw` from DragLawTable (src/caseSetup/dragLaws/: Darcy, Ergun).

Usage
    constant/porousProperties:
        zones { dam { dragLaw Ergun; D50 0.01; porosity 0.5; } }
\*---------------------------------------------------------------------------*/
#pragma once

#include <cmath>
#include <string>

namespace seep {

// Kozeny-Carman, eq. (8): intrinsic permeability [m^2] from porosity and grain size.
inline double kozenyCarman(double porosity, double d50)
{
    const double phi = porosity;
    return phi * phi * phi * d50 * d50 / (150.0 * (1.0 - phi) * (1.0 - phi));
}

// Ergun's inertial coefficient beta [1/m] for intrinsic permeability k and porosity phi.
inline double ergunBeta(double k, double porosity) { return 1.75 / (std::sqrt(150.0 * k) * std::pow(porosity, 1.5)); }

// The two coefficients of one soil: linear mu/k [kg/(m^3 s)] and quadratic beta [1/m].
struct DragCoefficients
{
    double linear = 0.0;    // mu / k
    double quadratic = 0.0; // beta (zero for the Darcy law)
};

// A soil's resistance law: its coefficients for intrinsic permeability k [m^2], porosity phi and
// dynamic viscosity mu [Pa s].
class DragLaw
{
public:
    virtual ~DragLaw() = default;
    virtual DragCoefficients coefficients(double k, double porosity, double mu) const = 0;
};

// Darcy velocity magnitude that balances a driving force per unit volume f = rho g i
// (i the hydraulic gradient): the positive root of beta rho q^2 + (mu/k) q - f = 0.
inline double balancedDarcySpeed(const DragCoefficients& c, double rho, double drivingForce)
{
    const double a = c.quadratic * rho, b = c.linear, f = drivingForce;
    if (a == 0.0) return f / b;
    // q = 2 f / (b + sqrt(b^2 + 4 a f)): the root without cancellation
    return 2.0 * f / (b + std::sqrt(b * b + 4.0 * a * f));
}

} // namespace seep
