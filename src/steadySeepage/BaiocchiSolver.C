#include "BaiocchiSolver.H"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <cmath>
#include <stdexcept>

namespace seep {

namespace {

// Free surface of column i: the zero of the pressure head, extrapolated linearly from the two highest
// nodes where it is positive (psi = -dw/dy is smooth up to the free boundary, w itself is not
// resolved there: the discrete contact set is only O(h) accurate).
double columnSurface(const SteadySolution& s, int i)
{
    int top = -1;
    for (int j = s.ny - 1; j >= 1; --j)
        if (s.pressureHead[s.node(i, j)] > 0.0)
        {
            top = j;
            break;
        }
    if (top < 0) return 0.0;
    const double p1 = s.pressureHead[s.node(i, top)], p0 = s.pressureHead[s.node(i, top - 1)];
    if (!(p0 > p1)) return s.y(top);
    return std::min(s.y(top) + p1 * s.hy / (p0 - p1), s.y(top + 1));
}

} // namespace

SteadySolution solveBaiocchi(const SeepageProblem& pr, int nx, int ny)
{
    if (!pr.law.linear()) throw std::invalid_argument("Baiocchi's transformation needs the Darcy law");
    if (nx < 4 || ny < 4) throw std::invalid_argument("the grid needs at least 4 x 4 cells");
    SteadySolution s;
    s.method = "Baiocchi";
    s.nx = nx;
    s.ny = ny;
    s.hx = pr.L / nx;
    s.hy = pr.H1 / ny;
    const double H1 = pr.H1, H2 = pr.H2, L = pr.L;

    std::vector<double> w(std::size_t(nx + 1) * (ny + 1), 0.0);
    for (int j = 0; j <= ny; ++j)
    {
        const double y = s.y(j);
        w[s.node(0, j)] = 0.5 * (H1 - y) * (H1 - y);
        w[s.node(nx, j)] = y < H2 ? 0.5 * (H2 - y) * (H2 - y) : 0.0;
    }
    for (int i = 0; i <= nx; ++i)
    {
        const double t = s.x(i) / L;
        w[s.node(i, 0)] = 0.5 * H1 * H1 * (1 - t) + 0.5 * H2 * H2 * t;
        w[s.node(i, ny)] = 0.0;
    }

    // unknowns: interior nodes; A = -lap (SPD M-matrix), f = -1 plus the boundary values
    const int mx = nx - 1, my = ny - 1;
    const long n = long(mx) * my;
    auto unknown = [&](int i, int j) { return long(j - 1) * mx + (i - 1); };
    const double cx = 1.0 / (s.hx * s.hx), cy = 1.0 / (s.hy * s.hy);
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::VectorXd f = Eigen::VectorXd::Constant(n, -1.0);
    for (int j = 1; j <= my; ++j)
        for (int i = 1; i <= mx; ++i)
        {
            const long r = unknown(i, j);
            triplets.emplace_back(r, r, 2 * cx + 2 * cy);
            const int ni[4] = {i - 1, i + 1, i, i};
            const int nj[4] = {j, j, j - 1, j + 1};
            for (int k = 0; k < 4; ++k)
            {
                const double c = k < 2 ? cx : cy;
                if (ni[k] == 0 || ni[k] == nx || nj[k] == 0 || nj[k] == ny)
                    f[r] += c * w[s.node(ni[k], nj[k])];
                else
                    triplets.emplace_back(r, unknown(ni[k], nj[k]), -c);
            }
        }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(triplets.begin(), triplets.end());

    // Primal-dual active set (Hintermueller, Ito, Kunisch 2003): on the active set w = 0, elsewhere
    // A w = f; a node is active next when its multiplier lambda = A w - f outweighs c w. For an
    // M-matrix it ends in finitely many steps with the exact discrete solution.
    std::vector<char> active(n, 0);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
    Eigen::SparseMatrix<double> M = A;
    solver.analyzePattern(M);
    const double c = 2 * cx + 2 * cy;
    for (s.iterations = 1; s.iterations <= 500; ++s.iterations)
    {
        M = A;
        Eigen::VectorXd rhs = f;
        for (int k = 0; k < M.outerSize(); ++k)
            for (Eigen::SparseMatrix<double>::InnerIterator it(M, k); it; ++it)
                if (active[it.row()] || active[it.col()]) it.valueRef() = it.row() == it.col() ? 1.0 : 0.0;
        for (long r = 0; r < n; ++r)
            if (active[r]) rhs[r] = 0.0;
        solver.factorize(M);
        if (solver.info() != Eigen::Success) throw std::runtime_error("Baiocchi: factorisation failed");
        u = solver.solve(rhs);
        const Eigen::VectorXd lambda = A * u - f;
        long changed = 0;
        for (long r = 0; r < n; ++r)
        {
            const char next = lambda[r] - c * u[r] > 1e-12 * c * H1 * H1 ? 1 : 0;
            if (next != active[r]) ++changed;
            active[r] = next;
        }
        s.residual = double(changed);
        if (changed == 0) break;
    }
    if (s.residual != 0) throw std::runtime_error("Baiocchi: the active set did not settle in 500 steps");
    for (int j = 1; j <= my; ++j)
        for (int i = 1; i <= mx; ++i) w[s.node(i, j)] = std::max(0.0, u[unknown(i, j)]);

    // psi = -dw/dy (second-order differences, one-sided at the base and the top)
    s.pressureHead.assign(w.size(), 0.0);
    for (int i = 0; i <= nx; ++i)
        for (int j = 0; j <= ny; ++j)
        {
            double dw;
            if (j == 0)
                dw = (-3 * w[s.node(i, 0)] + 4 * w[s.node(i, 1)] - w[s.node(i, 2)]) / (2 * s.hy);
            else if (j == ny)
                dw = 0.0;
            else
                dw = (w[s.node(i, j + 1)] - w[s.node(i, j - 1)]) / (2 * s.hy);
            s.pressureHead[s.node(i, j)] = std::max(0.0, -dw);
        }
    // exact on the faces: hydrostatic upstream, tail water and seepage face downstream
    for (int j = 0; j <= ny; ++j)
    {
        s.pressureHead[s.node(0, j)] = H1 - s.y(j);
        s.pressureHead[s.node(nx, j)] = std::max(0.0, H2 - s.y(j));
    }

    s.surfaceX.push_back(0.0);
    s.surfaceY.push_back(H1);
    for (int i = 1; i < nx; ++i)
    {
        s.surfaceX.push_back(s.x(i));
        s.surfaceY.push_back(columnSurface(s, i));
    }
    s.exitHeight = extrapolateExitPoint(s.x(nx - 2), s.surfaceY[nx - 2], s.x(nx - 1), s.surfaceY[nx - 1], pr);
    s.surfaceX.push_back(L);
    s.surfaceY.push_back(s.exitHeight);
    // the dry part of the grid holds psi = 0
    for (int i = 0; i <= nx; ++i)
        for (int j = 0; j <= ny; ++j)
            if (s.y(j) > s.surfaceAt(s.x(i))) s.pressureHead[s.node(i, j)] = 0.0;
    deriveFlow(s, pr);
    return s;
}

} // namespace seep
