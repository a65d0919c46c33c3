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

    A bedded soil (`anisotropy`, `beddingAngle`; docs/model.md section 2) has the permeability
    k_along along its bedding and k_across = anisotropy k_along across it: its linear drag is the
    tensor mu k^-1 = R diag(1/k_along, 1/k_across) R^T (R the rotation by the bedding's angle),
    beddedLinearDrag; the quadratic term beta rho |q| q stays isotropic, with beta of k_along.

Usage
    constant/porousProperties:
        zones { dam { dragLaw Ergun; D50 0.01; porosity 0.5; } }
        zones { clay { dragLaw Darcy; K 1e-6; porosity 0.4; anisotropy 0.1; beddingAngle 10; } }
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

// The linear drag of a bedded soil in 2-D, mu k^-1 = isotropic I + T with T traceless symmetric,
// T = (xx xy; xy -xx). With c = mu/k_along (the law's linear coefficient: mu k^-1 scales as 1/k,
// so c/a is mu/k_across), a = k_across/k_along and the bedding at theta from +x, R = (cos -sin;
// sin cos):
//   R diag(c, c/a) R^T = (c + c/a)/2 I + (c - c/a)/2 R diag(1, -1) R^T,
//   R diag(1, -1) R^T = (cos^2 - sin^2, 2 sin cos; 2 sin cos, sin^2 - cos^2)
//                     = (cos 2theta, sin 2theta; sin 2theta, -cos 2theta),
// so isotropic = (c + c/a)/2, xx = (c - c/a)/2 cos 2theta, xy = (c - c/a)/2 sin 2theta. T's
// eigenvalues are +-|c - c/a|/2, the tensor's c and c/a. a = 1 gives isotropic = c exactly, T = 0.
struct BeddedLinearDrag
{
    double isotropic = 0.0;
    double xx = 0.0, xy = 0.0;
};

inline BeddedLinearDrag beddedLinearDrag(double linearAlong, double anisotropy, double angle)
{
    const double across = linearAlong / anisotropy;
    const double half = 0.5 * (linearAlong - across);
    return {0.5 * (linearAlong + across), half * std::cos(2.0 * angle), half * std::sin(2.0 * angle)};
}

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
