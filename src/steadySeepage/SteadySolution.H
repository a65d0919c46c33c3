/*---------------------------------------------------------------------------*\
Description
    A steady seepage solution on a rectangular grid of nodes over [0, L] x [0, H1] (the wet region
    never rises above H1), whichever method produced it, and what is derived from it: the Darcy
    velocity, the discharge through vertical sections, the free surface and its exit point.
\*---------------------------------------------------------------------------*/
#pragma once

#include "SeepageProblem.H"

#include <string>
#include <vector>

namespace seep {

struct SteadySolution
{
    std::string method;
    int nx = 0, ny = 0;                     // cells; nodes are (nx + 1) x (ny + 1), x fastest
    double hx = 0, hy = 0;                  // node spacing
    std::vector<double> pressureHead;       // psi = p / (rho g) >= 0; 0 in the dry region
    std::vector<double> qx, qy;             // Darcy velocity [m/s]
    std::vector<double> surfaceX, surfaceY; // the free surface y = s(x), upstream face to exit point
    double exitHeight = 0;                  // where the free surface meets the downstream face
    double discharge = 0;                   // per unit width [m^2/s], mean over the interior sections
    double dischargeSpread = 0;             // (max - min) / mean of the section discharges: conservation check
    int iterations = 0;
    double residual = 0; // the method's own convergence measure at the end

    long node(int i, int j) const { return long(j) * (nx + 1) + i; }
    double x(int i) const { return i * hx; }
    double y(int j) const { return j * hy; }
    // Bilinear interpolation of the pressure head and the Darcy velocity (0 above the grid; x is
    // clamped to [0, L]).
    double pressureHeadAt(double x, double y) const { return interpolate(pressureHead, x, y); }
    double qxAt(double x, double y) const { return interpolate(qx, x, y); }
    double qyAt(double x, double y) const { return interpolate(qy, x, y); }
    double interpolate(const std::vector<double>& nodeValues, double x, double y) const;
    // The free surface height at x, linear between the samples.
    double surfaceAt(double x) const;
};

// The exit point from the surface heights y1, y2 of the last two interior columns x1 < x2: the free
// surface meets a vertical seepage face tangentially, s(x) ~ s_e + b sqrt(L - x) near it (so s(x)
// itself extrapolates badly); the result is kept between H2 and y2.
double extrapolateExitPoint(double x1, double y1, double x2, double y2, const SeepageProblem& problem);

// Fills the Darcy velocity (central differences of the head, the law's conductivity), the section
// discharges and their mean from pressureHead; needs nx, ny, hx, hy and the surface.
void deriveFlow(SteadySolution& s, const SeepageProblem& problem);

} // namespace seep
