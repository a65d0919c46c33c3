#include "MappedFreeSurfaceSolver.H"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace seep {

namespace {

// Bilinear element on the unit square, corners counter-clockwise from (0,0).
constexpr std::array<double, 4> cornerXi{0, 1, 1, 0}, cornerEta{0, 0, 1, 1};

struct Gradients
{
    std::array<double, 4> dx, dy; // dN_a/dx, dN_a/dy
    double detJ;
};

Gradients shapeGradients(const std::array<double, 4>& X, const std::array<double, 4>& Y, double xi, double eta)
{
    std::array<double, 4> dXi, dEta;
    for (int a = 0; a < 4; ++a)
    {
        const double sx = cornerXi[a] ? xi : 1 - xi, sy = cornerEta[a] ? eta : 1 - eta;
        dXi[a] = (cornerXi[a] ? 1.0 : -1.0) * sy;
        dEta[a] = (cornerEta[a] ? 1.0 : -1.0) * sx;
    }
    double j11 = 0, j12 = 0, j21 = 0, j22 = 0; // d(x,y)/d(xi,eta)
    for (int a = 0; a < 4; ++a)
    {
        j11 += dXi[a] * X[a];
        j12 += dXi[a] * Y[a];
        j21 += dEta[a] * X[a];
        j22 += dEta[a] * Y[a];
    }
    Gradients g;
    g.detJ = j11 * j22 - j12 * j21;
    for (int a = 0; a < 4; ++a)
    {
        g.dx[a] = (j22 * dXi[a] - j12 * dEta[a]) / g.detJ;
        g.dy[a] = (-j21 * dXi[a] + j11 * dEta[a]) / g.detJ;
    }
    return g;
}

// The boundary-fitted mesh, its head field and one Picard/trial-surface step.
class TrialSurface
{
public:
    // First trial surface: a coarser solution's, or Dupuit's parabola lifted to a seepage face of
    // a tenth of the drop.
    TrialSurface(const SeepageProblem& pr, int nx, int ny, const SteadySolution* coarse)
        : pr_(pr), nx_(nx), ny_(ny), rows_(ny + 1)
    {
        const double H1 = pr.H1, H2 = pr.H2;
        s_.resize(nx + 1);
        for (int i = 0; i <= nx; ++i)
        {
            const double t = (X(i) / pr.L);
            s_[i] = coarse ? coarse->surfaceAt(X(i)) : std::sqrt(H1 * H1 * (1 - t) + H2 * H2 * t) + 0.1 * (H1 - H2) * t;
        }
        head_.assign(std::size_t(nx + 1) * rows_, H1);
        K_.assign(std::size_t(nx) * ny, pr.law.K);
        A_.resize(unknowns(), unknowns());
    }

    // evenly spaced columns, the same as the output grid's
    double X(int i) const { return pr_.L * double(i) / nx_; }
    double Y(int i, int j) const { return s_[i] * j / ny_; }
    double head(int i, int j) const { return head_[node(i, j)]; }
    double& surface(int i) { return s_[i]; }
    const std::vector<double>& surface() const { return s_; }

    // Solves for the head on the current surface with the current conductivities.
    void solve()
    {
        std::vector<Eigen::Triplet<double>> triplets;
        triplets.reserve(std::size_t(nx_) * ny_ * 16);
        Eigen::VectorXd rhs = Eigen::VectorXd::Zero(unknowns());
        for (int i = 0; i < nx_; ++i)
            for (int j = 0; j < ny_; ++j)
            {
                const Element e = element(i, j);
                double k[4][4] = {};
                for (double gx : gauss_)
                    for (double gy : gauss_)
                    {
                        const Gradients g = shapeGradients(e.x, e.y, gx, gy);
                        const double wgt = 0.25 * g.detJ * K_[std::size_t(i) * ny_ + j];
                        for (int a = 0; a < 4; ++a)
                            for (int b = 0; b < 4; ++b) k[a][b] += wgt * (g.dx[a] * g.dx[b] + g.dy[a] * g.dy[b]);
                    }
                for (int a = 0; a < 4; ++a)
                {
                    if (fixed(e.i[a], e.j[a])) continue;
                    const long r = unknown(e.i[a], e.j[a]);
                    for (int b = 0; b < 4; ++b)
                    {
                        if (fixed(e.i[b], e.j[b]))
                            rhs[r] -= k[a][b] * faceHead(e.i[b], e.j[b]);
                        else
                            triplets.emplace_back(r, unknown(e.i[b], e.j[b]), k[a][b]);
                    }
                }
            }
        A_.setFromTriplets(triplets.begin(), triplets.end());
        if (!analysed_)
        {
            solver_.analyzePattern(A_);
            analysed_ = true;
        }
        solver_.factorize(A_);
        if (solver_.info() != Eigen::Success) throw std::runtime_error("trial free surface: factorisation failed");
        const Eigen::VectorXd h = solver_.solve(rhs);
        for (int i = 0; i <= nx_; ++i)
            for (int j = 0; j < rows_; ++j) head_[node(i, j)] = fixed(i, j) ? faceHead(i, j) : h[unknown(i, j)];
    }

    // Picard step of a nonlinear law: each element's conductivity at its centre gradient. Returns
    // the largest relative change.
    double updateConductivity()
    {
        if (pr_.law.linear()) return 0.0;
        double change = 0.0;
        for (int i = 0; i < nx_; ++i)
            for (int j = 0; j < ny_; ++j)
            {
                const Element e = element(i, j);
                const Gradients g = shapeGradients(e.x, e.y, 0.5, 0.5);
                double gx = 0, gy = 0;
                for (int a = 0; a < 4; ++a)
                {
                    gx += g.dx[a] * head(e.i[a], e.j[a]);
                    gy += g.dy[a] * head(e.i[a], e.j[a]);
                }
                double& Ke = K_[std::size_t(i) * ny_ + j];
                const double next = pr_.law.conductivity(std::hypot(gx, gy));
                change = std::max(change, std::abs(next - Ke) / next);
                Ke = next;
            }
        return change;
    }

private:
    struct Element
    {
        std::array<double, 4> x, y;
        std::array<int, 4> i, j;
    };
    const SeepageProblem& pr_;
    const int nx_, ny_, rows_;
    std::vector<double> s_, head_, K_;
    Eigen::SparseMatrix<double> A_;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
    bool analysed_ = false;
    const double gauss_[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};

    long node(int i, int j) const { return long(i) * rows_ + j; }
    // unknowns: the nodes of the interior columns; the heads on the two faces are given
    bool fixed(int i, int) const { return i == 0 || i == nx_; }
    long unknown(int i, int j) const { return long(i - 1) * rows_ + j; }
    long unknowns() const { return long(nx_ - 1) * rows_; }
    double faceHead(int i, int j) const
    {
        if (i == 0) return pr_.H1;
        const double y = Y(i, j);
        return y <= pr_.H2 ? pr_.H2 : y;
    }
    Element element(int i, int j) const
    {
        Element e;
        e.i = {i, i + 1, i + 1, i};
        e.j = {j, j, j + 1, j + 1};
        for (int a = 0; a < 4; ++a)
        {
            e.x[a] = X(e.i[a]);
            e.y[a] = Y(e.i[a], e.j[a]);
        }
        return e;
    }
};

} // namespace

SteadySolution solveMappedFreeSurface(const SeepageProblem& pr, int nx, int ny, const FreeSurfaceIteration& control,
                                      std::ostream* log)
{
    if (nx < 4 || ny < 4) throw std::invalid_argument("the grid needs at least 4 x 4 cells");
    // nested iteration: the smooth part of the surface, slowest to settle, comes from coarser grids
    std::unique_ptr<SteadySolution> coarse;
    if (nx % 2 == 0 && ny % 2 == 0 && nx >= 32 && ny >= 32)
        coarse = std::make_unique<SteadySolution>(solveMappedFreeSurface(pr, nx / 2, ny / 2, control, log));
    const double L = pr.L, H1 = pr.H1, H2 = pr.H2;
    TrialSurface mesh(pr, nx, ny, coarse.get());
    if (log) *log << "  grid " << nx << " x " << ny << '\n';
    SteadySolution out;
    out.method = pr.law.linear() ? "trial free surface (Darcy)" : "trial free surface (Ergun, Picard)";
    int steps = 0;

    // Inner iteration, exit point E held: the interior surface moves to zero pressure, s <- h(x, s)
    // (and the conductivity follows the head). Returns how far the settled surface, extrapolated to
    // the face with the tangential exit law (extrapolateExitPoint), misses E.
    auto settle = [&](double E) {
        mesh.surface(nx) = E;
        double change = 1.0;
        for (int it = 0; it < control.maxIterations && change >= control.tolerance; ++it, ++steps)
        {
            mesh.solve();
            change = mesh.updateConductivity();
            for (int i = 1; i < nx; ++i)
            {
                double& si = mesh.surface(i);
                const double next = std::clamp(si + control.relaxation * (mesh.head(i, ny) - si), 1e-3 * H1, H1);
                change = std::max(change, std::abs(next - si) / H1);
                si = next;
            }
        }
        if (!(change < control.tolerance))
            throw std::runtime_error("trial free surface: the surface did not settle in " +
                                     std::to_string(control.maxIterations) + " steps");
        return extrapolateExitPoint(mesh.X(nx - 2), mesh.surface(nx - 2), mesh.X(nx - 1), mesh.surface(nx - 1), pr) - E;
    };

    // Outer iteration: the exit point is where the settled surface meets the face, E = exit(E),
    // solved by the secant method on [H2, H1] (the simultaneous update of E and s is unstable).
    double E0 = coarse ? coarse->exitHeight : H2 + 0.3 * (H1 - H2);
    double E1 = E0 + (coarse ? 1e-3 : 0.05) * (H1 - H2);
    double g0 = settle(E0), g1 = settle(E1);
    int outer = 0;
    for (outer = 0; outer < 100; ++outer)
    {
        if (log) *log << "    exit point " << E1 << " m: residual " << g1 << " m (" << steps << " solves)\n";
        if (std::abs(g1) < control.tolerance * H1) break;
        double E2 = g1 != g0 ? E1 - g1 * (E1 - E0) / (g1 - g0) : E1 + g1;
        E2 = std::clamp(E2, H2, H1);
        E0 = E1;
        g0 = g1;
        E1 = E2;
        g1 = settle(E1);
    }
    if (!(std::abs(g1) < control.tolerance * H1))
        throw std::runtime_error("trial free surface: the exit point did not converge");
    out.iterations = steps;
    out.residual = std::abs(g1) / H1;
    const std::vector<double>& s = mesh.surface();

    // sample on the rectangular grid: its columns are the mesh's, the head linear between mesh nodes
    out.nx = nx;
    out.ny = ny;
    out.hx = L / nx;
    out.hy = H1 / ny;
    out.pressureHead.assign(std::size_t(nx + 1) * (ny + 1), 0.0);
    for (int i = 0; i <= nx; ++i)
    {
        for (int j = 0; j <= ny && out.y(j) <= s[i]; ++j)
        {
            const double f = std::min(out.y(j) / s[i] * ny, double(ny));
            const int jm = std::min(int(f), ny - 1);
            const double z = f - jm;
            const double h = (1 - z) * mesh.head(i, jm) + z * mesh.head(i, jm + 1);
            out.pressureHead[out.node(i, j)] = std::max(0.0, h - out.y(j));
        }
        out.surfaceX.push_back(mesh.X(i));
        out.surfaceY.push_back(s[i]);
    }
    out.exitHeight = s[nx];
    deriveFlow(out, pr);
    return out;
}

} // namespace seep
