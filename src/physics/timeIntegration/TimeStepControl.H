/*---------------------------------------------------------------------------*\
Description
    Adaptive time step: the smallest of four stability limits, each scaled by its coefficient
    from controlDict (maxCo, maxForceCo, maxViscousCo, maxDragCo):
      courant  C h / max(c_a + |v_a|)          acoustic CFL, c_a = c0 (rho_a/rho0)^((gamma-1)/2)
      force    C sqrt(h / max|dv_a/dt|)
      viscous  C h^2 rho0 / mu                  laminar viscosity only
      drag     C / max lambda_a,  lambda_a = S_a (mu/(k rho_a) + 2 beta |v_a|): the decay rate of the
               explicit drag (d/dv of beta|v|v is 2 beta|v|); soil cases with dragIntegration explicit only.
               In a bedded soil mu/k is the largest eigenvalue of mu k^-1, m + |Dev| (SoilCoupling.H),
               and lambda_a the sum of the two parts' largest eigenvalues, which bounds the largest
               eigenvalue of the drag's Jacobian S (mu k^-1 / rho + beta (|v| I + v v^T / |v|))
\*---------------------------------------------------------------------------*/
#pragma once

#include "Divergence.H"
#include "SoilCoupling.H"
#include "System.H"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace seep {

struct TimeStepCoefficients
{
    double courant = 0.2;
    double force = 0.25;
    double viscous = 0.125;
    double drag = 0.5;
    double maxDeltaT = 1.0;
};

struct TimeStepChoice
{
    double dt = 0.0;
    const char* limit = "courant";
    double maxSpeed = 0.0;
};

template<int D>
TimeStepChoice selectTimeStep(const System<D>& sys, const TimeStepCoefficients& c, bool laminar, bool explicitDrag)
{
    const auto& f = sys.fluid;
    const auto& eos = sys.constants.eos;
    double cvMax = 0.0, aMax = 0.0, lambdaMax = 0.0, vMax = 0.0;
    long bad = -1;
    const long n = long(f.size());
    const bool bedded = f.use().anisotropic;
#pragma omp parallel for schedule(static) reduction(max : cvMax, aMax, lambdaMax, vMax, bad)
    for (long i = 0; i < n; ++i)
    {
        const double speed = f.v[i].norm();
        if (!std::isfinite(speed) || !std::isfinite(f.rho[i]) || !(f.rho[i] > 0.0)) bad = i;
        if (f.kind[i] == Kind::fluid && outsideDensityBand(f.rho[i], eos.rho0)) bad = i;
        vMax = std::max(vMax, speed);
        if (f.kind[i] != Kind::fluid) continue;
        cvMax = std::max(cvMax, eos.soundSpeed(f.rho[i]) + speed);
        const Vec<D> a = f.dvdt[i].template cast<double>();
        aMax = std::max(aMax, a.norm());
        if (!std::isfinite(a.squaredNorm())) bad = i;
        if (sys.hasSoil() && explicitDrag)
        {
            const double linear = bedded ? f.dragLinear[i] + f.dragDeviator[i].norm() : f.dragLinear[i];
            lambdaMax = std::max(lambdaMax, f.soilShepard[i] * (linear / f.rho[i] + 2.0 * f.dragQuadratic[i] * speed));
        }
    }
    if (bad >= 0)
    {
        const bool band = std::isfinite(f.rho[bad]) && f.rho[bad] > 0.0 && outsideDensityBand(f.rho[bad], eos.rho0);
        throw DivergenceError(particleState(f, std::size_t(bad)) +
                                  (band ? " (outside the band rho0 (1 +- " + std::to_string(densityBand).substr(0, 3) +
                                              ") of weak compressibility)"
                                        : " (not a finite, positive state)"),
                              bad);
    }

    TimeStepChoice choice;
    choice.maxSpeed = vMax;
    choice.dt = c.maxDeltaT;
    choice.limit = "maxDeltaT";
    auto consider = [&](double dt, const char* name) {
        if (dt < choice.dt)
        {
            choice.dt = dt;
            choice.limit = name;
        }
    };
    consider(c.courant * sys.h / std::max(cvMax, eos.c0), "courant");
    if (aMax > 0.0) consider(c.force * std::sqrt(sys.h / aMax), "force");
    if (laminar && sys.constants.mu > 0.0) consider(c.viscous * sys.h * sys.h * eos.rho0 / sys.constants.mu, "viscous");
    if (lambdaMax > 0.0) consider(c.drag / lambdaMax, "drag");
    return choice;
}

} // namespace seep
