/*---------------------------------------------------------------------------*\
Description
    A run that cannot go on: a water particle whose state is not finite, whose density left the
    band that weak compressibility allows, or that escaped the domain. The error names the
    particle, where it is and what it carries; explainDivergence adds the rates of its terms, the
    largest of each first (the term that blew up).
\*---------------------------------------------------------------------------*/
#pragma once

#include "FluidForces.H"
#include "SoilCoupling.H"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace seep {

class DivergenceError : public std::runtime_error
{
public:
    // `index`: the particle's place in sys.fluid at the time of the error (-1: none)
    DivergenceError(const std::string& message, long index) : std::runtime_error(message), index_(index) {}
    long index() const { return index_; }

private:
    long index_;
};

// Weak compressibility keeps |rho/rho0 - 1| near 1 % (c0 of ten times the flow speed: Mach 0.1,
// Monaghan 1994; the hydrostatic compression g H / c0^2 likewise); wave impacts reach a few %.
// A particle 30 % off, thirty times the design value, is one the scheme no longer describes:
// the equation of state then gives pressures beyond anything c0 was chosen for.
constexpr double densityBand = 0.3;

inline bool outsideDensityBand(double rho, double rho0) { return !(std::abs(rho / rho0 - 1.0) <= densityBand); }

// The state of water particle i, for the error's message.
template<int D>
std::string particleState(const FluidParticles<D>& f, std::size_t i)
{
    std::ostringstream m;
    m << "particle " << f.id[i] << " at (" << f.x[i].transpose() << ") has velocity (" << f.v[i].transpose()
      << "), density " << f.rho[i] << ", acceleration (" << f.dvdt[i].transpose() << "), d rho/dt " << f.drhodt[i];
    return m.str();
}

// The terms of dv/dt and d rho/dt of water particle i, each summed alone, largest first.
template<int D, class Forces>
std::string explainDivergence(const System<D>& sys, const Forces& forces, std::size_t i)
{
    const RateBreakdown<D> t = forces.explain(sys, int(i));
    std::vector<std::pair<double, std::string>> dv, drho;
    for (const RatePart<D>& p : t.parts)
        (p.acceleration ? dv : drho).push_back({p.acceleration ? p.dvdt.norm() : std::abs(p.drhodt), p.label});
    const auto& f = sys.fluid;
    if (f.use().soil)
        dv.push_back(
            {f.use().anisotropic ? dragDeceleration(f, i).norm() : dragRate(f, i) * f.v[i].norm(), "soil drag"});
    // largest first, a term that is not finite before all (NaN would break the ordering)
    const auto key = [](double v) { return std::isfinite(v) ? v : std::numeric_limits<double>::infinity(); };
    const auto byMagnitude = [&](const auto& a, const auto& b) { return key(a.first) > key(b.first); };
    std::sort(dv.begin(), dv.end(), byMagnitude);
    std::sort(drho.begin(), drho.end(), byMagnitude);
    std::ostringstream m;
    m << std::setprecision(4) << "the largest term of its acceleration is the " << dv[0].second << " (|dv/dt| "
      << dv[0].first << " m/s2; then";
    for (std::size_t k = 1; k < dv.size(); ++k) m << (k > 1 ? ", " : " ") << dv[k].second << ' ' << dv[k].first;
    m << "), of its d rho/dt the " << drho[0].second << " (" << drho[0].first << " kg/m3/s; then";
    for (std::size_t k = 1; k < drho.size(); ++k) m << (k > 1 ? ", " : " ") << drho[k].second << ' ' << drho[k].first;
    m << ')';
    return m.str();
}

} // namespace seep
