#include "SteadySolution.H"

#include <algorithm>
#include <cmath>

namespace seep {

double SteadySolution::interpolate(const std::vector<double>& f, double xp, double yp) const
{
    if (yp >= ny * hy || yp < 0.0) return 0.0;
    const double fx = std::clamp(xp / hx, 0.0, double(nx)), fy = yp / hy;
    const int i = std::min(int(fx), nx - 1), j = std::min(int(fy), ny - 1);
    const double a = fx - i, b = fy - j;
    return (1 - a) * (1 - b) * f[node(i, j)] + a * (1 - b) * f[node(i + 1, j)] + (1 - a) * b * f[node(i, j + 1)] +
           a * b * f[node(i + 1, j + 1)];
}

double SteadySolution::surfaceAt(double xp) const
{
    if (surfaceX.empty()) return 0.0;
    if (xp <= surfaceX.front()) return surfaceY.front();
    if (xp >= surfaceX.back()) return surfaceY.back();
    const auto k = std::size_t(std::upper_bound(surfaceX.begin(), surfaceX.end(), xp) - surfaceX.begin());
    const double t = (xp - surfaceX[k - 1]) / (surfaceX[k] - surfaceX[k - 1]);
    return (1 - t) * surfaceY[k - 1] + t * surfaceY[k];
}

double extrapolateExitPoint(double x1, double y1, double x2, double y2, const SeepageProblem& problem)
{
    const double r1 = std::sqrt(problem.L - x1), r2 = std::sqrt(problem.L - x2);
    const double b = (y1 - y2) / (r1 - r2);
    return std::clamp(y2 - b * r2, std::min(problem.H2, y2), y2);
}

void deriveFlow(SteadySolution& s, const SeepageProblem& problem)
{
    const long n = long(s.nx + 1) * (s.ny + 1);
    s.qx.assign(n, 0.0);
    s.qy.assign(n, 0.0);
    auto head = [&](int i, int j) { return s.pressureHead[s.node(i, j)] + s.y(j); };
    // second-order differences, one-sided on the grid's edges
    auto dHead = [&](int i, int j, bool alongX) {
        const int m = alongX ? s.nx : s.ny;
        const int k = alongX ? i : j;
        const double h = alongX ? s.hx : s.hy;
        auto f = [&](int kk) { return alongX ? head(kk, j) : head(i, kk); };
        if (k == 0) return (-3 * f(0) + 4 * f(1) - f(2)) / (2 * h);
        if (k == m) return (3 * f(m) - 4 * f(m - 1) + f(m - 2)) / (2 * h);
        return (f(k + 1) - f(k - 1)) / (2 * h);
    };
    for (int j = 0; j <= s.ny; ++j)
        for (int i = 0; i <= s.nx; ++i)
        {
            if (s.y(j) > s.surfaceAt(s.x(i)) + 1e-12 * problem.H1) continue; // dry
            const double gx = dHead(i, j, true), gy = dHead(i, j, false);
            const double K = problem.law.conductivity(std::hypot(gx, gy));
            s.qx[s.node(i, j)] = -K * gx;
            s.qy[s.node(i, j)] = -K * gy;
        }

    // Discharge through the mid-columns x_{i+1/2}: trapezoidal rule over every node pair, with the
    // horizontal head difference across the pair. The pressure head is continuous and zero above the
    // surface, so for the Darcy law this is exactly -K d/dx of the column integral of psi (the
    // Baiocchi identity), second order; for Ergun the conductivity is taken at the pair's gradient.
    double qMin = 1e300, qMax = -1e300, qSum = 0.0;
    int sections = 0;
    for (int i = 0; i < s.nx; ++i)
    {
        double q = 0.0;
        for (int j = 0; j <= s.ny; ++j)
        {
            const double dpsi = s.pressureHead[s.node(i + 1, j)] - s.pressureHead[s.node(i, j)];
            if (dpsi == 0.0) continue;
            const double gx = dpsi / s.hx;
            double K = problem.law.K;
            if (!problem.law.linear())
            {
                const double gy = 0.5 * (dHead(i, j, false) + dHead(i + 1, j, false));
                K = problem.law.conductivity(std::hypot(gx, gy));
            }
            q += (j == 0 || j == s.ny ? 0.5 : 1.0) * s.hy * (-K * gx);
        }
        // the first and last sections touch the faces, where the one-sided gradients are least accurate
        if (i == 0 || i == s.nx - 1) continue;
        qMin = std::min(qMin, q);
        qMax = std::max(qMax, q);
        qSum += q;
        ++sections;
    }
    s.discharge = sections > 0 ? qSum / sections : 0.0;
    s.dischargeSpread = sections > 0 ? (qMax - qMin) / s.discharge : 0.0;
}

} // namespace seep
