// The general steady seepage solver (src/steadySeepage/FiniteElementSeepage.H) on its CGAL mesh
// (SeepageMesh.H): exact solutions, the grid methods of the rectangular dam as references,
// conservation. Each test prints the numbers its tolerances rest on ("[ measured ]").
#include "BaiocchiSolver.H"
#include "FiniteElementSeepage.H"
#include "MappedFreeSurfaceSolver.H"
#include "SeepageMesh.H"

#include <gtest/gtest.h>

#include <gsl/gsl_sf_ellint.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>

using namespace seep;

namespace {

SteadyZone zone(const std::string& name, std::vector<Point2> polygon, double K)
{
    SteadyZone z;
    z.name = name;
    z.polygon = std::move(polygon);
    z.Kmajor = z.Kminor = K;
    return z;
}

std::vector<Point2> box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

Point2 rotated(const Point2& p, double a)
{
    return {std::cos(a) * p[0] - std::sin(a) * p[1], std::sin(a) * p[0] + std::cos(a) * p[1]};
}

double secondsSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The highest point of the free surface above x (NaN if none).
double surfaceAt(const FiniteElementSolution& s, double x)
{
    double best = std::nan("");
    for (const auto& line : s.freeSurface)
        for (std::size_t k = 0; k + 1 < line.size(); ++k)
        {
            const Point2 &a = line[k], &b = line[k + 1];
            if ((a[0] - x) * (b[0] - x) > 0 || a[0] == b[0]) continue;
            const double y = a[1] + (x - a[0]) / (b[0] - a[0]) * (b[1] - a[1]);
            if (!(y <= best)) best = y;
        }
    return best;
}

// A confined layer [0, L] x [0, T] between impervious walls, reservoirs at levels H1 (x < 0) and H2
// (x > L) above it, so that the soil is saturated throughout; the whole rotated by `turn` about the
// origin.
struct Layer
{
    double L = 10, T = 4, H1 = 30, H2 = 25, turn = 0;
    SteadyDomain domain(std::vector<SteadyZone> zones, double meshSize) const
    {
        SteadyDomain d;
        auto place = [&](std::vector<Point2> poly) {
            for (Point2& p : poly) p = rotated(p, turn);
            return poly;
        };
        for (SteadyZone& z : zones)
        {
            z.polygon = place(z.polygon);
            z.angle += turn;
            d.zones.push_back(z);
        }
        d.walls = {place(box(-1, -1, L + 1, 0)), place(box(-1, T, L + 1, T + 1))};
        d.reservoirs = {{"upstream", H1}, {"downstream", H2}};
        const double turnBack = -turn, length = L;
        d.reservoirAt = [turnBack, length](const Point2& p) {
            const Point2 q = rotated(p, turnBack);
            return q[0] < 0 ? 0 : (q[0] > length ? 1 : -1);
        };
        d.meshSize = meshSize;
        return d;
    }
};

// The rectangular dam of docs/model.md section 3 (steadySeepageTests.C): L = 5, H1 = 10, H2 = 2 on an
// impervious base, the soil up to H1.
SteadyDomain rectangularDam(double meshSize, double K = 0.1, double b = 0)
{
    SteadyDomain d;
    SteadyZone z = zone("dam", box(0, 0, 5, 10), K);
    z.b = b;
    d.zones = {z};
    d.walls = {box(-1, -1, 6, 0)};
    d.reservoirs = {{"upstream", 10.0}, {"downstream", 2.0}};
    d.reservoirAt = [](const Point2& p) { return p[0] < 0 && p[1] <= 10 ? 0 : (p[0] > 5 && p[1] <= 2 ? 1 : -1); };
    d.meshSize = meshSize;
    return d;
}

SeepageProblem rectangularDamProblem(double K = 0.1, double b = 0)
{
    SeepageProblem p;
    p.L = 5;
    p.H1 = 10;
    p.H2 = 2;
    p.law = SeepageLaw{K, b};
    return p;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// The area fraction of a linear function's positive part and its derivatives

TEST(PositiveFraction, CornersAndDerivatives)
{
    std::array<double, 3> d;
    // the corner triangle cut at the edges' midpoints: a quarter of the area
    EXPECT_DOUBLE_EQ(positiveFraction({1, -1, -1}, d), 0.25);
    EXPECT_DOUBLE_EQ(positiveFraction({1, 1, -1}, d), 0.75);
    EXPECT_DOUBLE_EQ(positiveFraction({-1, -2, 0}, d), 0.0);
    EXPECT_DOUBLE_EQ(positiveFraction({1, 2, 0}, d), 1.0);
    // central differences with step 1e-6: truncation ~1e-12 relative, round-off ~1e-10 (the
    // largest difference measured over 10^5 random triangles is 3e-9, where a corner is near 0)
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-1, 1);
    double worst = 0;
    for (int k = 0; k < 100000; ++k)
    {
        const std::array<double, 3> p{u(gen), u(gen), u(gen)};
        positiveFraction(p, d);
        for (int i = 0; i < 3; ++i)
        {
            std::array<double, 3> pp = p, pm = p, dd;
            pp[i] += 1e-6;
            pm[i] -= 1e-6;
            const double fd = (positiveFraction(pp, dd) - positiveFraction(pm, dd)) / 2e-6;
            worst = std::max(worst, std::abs(fd - d[i]) / (1 + std::abs(d[i])));
        }
    }
    std::printf("[ measured ] derivative of the positive fraction vs central differences: %.2e\n", worst);
    EXPECT_LT(worst, 1e-6);
}

// The smoothstep fraction: against Monte Carlo sampling of the triangle (10^6 points: standard
// error below 5e-4), its limits, and -> the sharp fraction as delta -> 0 (within ~delta / spread).
TEST(PositiveFraction, SmoothedFraction)
{
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(0, 1);
    auto S = [](double p, double d) {
        const double t = std::clamp((p + d) / (2 * d), 0.0, 1.0);
        return t * t * (3 - 2 * t);
    };
    for (const std::array<double, 3>& p :
         {std::array<double, 3>{0.3, -0.2, 0.05}, std::array<double, 3>{0.1, 0.1, -0.4},
          std::array<double, 3>{-0.05, 0.02, 0.01}})
    {
        double sum = 0;
        const int n = 1000000;
        for (int k = 0; k < n; ++k)
        {
            double a = u(gen), b = u(gen);
            if (a + b > 1)
            {
                a = 1 - a;
                b = 1 - b;
            }
            sum += S((1 - a - b) * p[0] + a * p[1] + b * p[2], 0.1);
        }
        EXPECT_NEAR(smoothedPositiveFraction(p, 0.1), sum / n, 2e-3);
        std::array<double, 3> d;
        EXPECT_NEAR(smoothedPositiveFraction(p, 1e-9), positiveFraction(p, d), 1e-7);
    }
    // constant on the element: the smoothstep itself; far from 0: 0 or 1
    EXPECT_NEAR(smoothedPositiveFraction({0.02, 0.02, 0.02}, 0.1), S(0.02, 0.1), 1e-14);
    EXPECT_EQ(smoothedPositiveFraction({0.2, 0.3, 0.4}, 0.1), 1.0);
    EXPECT_EQ(smoothedPositiveFraction({-0.2, -0.3, -0.4}, 0.1), 0.0);
}

// ---------------------------------------------------------------------------------------------
// The mesh

TEST(SeepageMesh, RectangularDamQualityAndBoundaries)
{
    const SteadyDomain d = rectangularDam(0.4);
    const SeepageMesh m = buildSeepageMesh(d);
    double area = 0, longest = 0;
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
    {
        EXPECT_GT(m.area(int(t)), 0.0);
        area += m.area(int(t));
        for (int i = 0; i < 3; ++i)
        {
            const Point2 &a = m.nodes[m.triangles[t][i]], &b = m.nodes[m.triangles[t][(i + 1) % 3]];
            longest = std::max(longest, std::hypot(b[0] - a[0], b[1] - a[1]));
        }
    }
    EXPECT_NEAR(area, 50.0, 1e-12);
    EXPECT_LE(longest, 0.4 * (1 + 1e-12)); // Delaunay_mesh_size_criteria_2 bounds the longest edge
    // the mesher's angle bound B = 0.125: arcsin(sqrt(B)) = 20.7 deg (every input angle is 90 deg)
    EXPECT_GE(m.minimumAngle(), std::asin(std::sqrt(0.125)) * (1 - 1e-9));
    // the tail water level cuts the downstream face at a node
    bool levelNode = false;
    for (const Point2& p : m.nodes) levelNode |= p[0] == 5 && std::abs(p[1] - 2) < 1e-12;
    EXPECT_TRUE(levelNode);
    std::map<BoundaryKind, double> length;
    for (const SeepageBoundaryEdge& e : m.boundary)
    {
        const Point2 &a = m.nodes[e.nodes[0]], &b = m.nodes[e.nodes[1]];
        length[e.kind] += std::hypot(b[0] - a[0], b[1] - a[1]);
        // no boundary edge straddles a level
        EXPECT_FALSE((a[1] - 2) * (b[1] - 2) < -1e-24);
    }
    EXPECT_NEAR(length[BoundaryKind::NoFlow], 5.0, 1e-12);     // the base
    EXPECT_NEAR(length[BoundaryKind::Submerged], 12.0, 1e-12); // upstream face and tail water
    EXPECT_NEAR(length[BoundaryKind::Exposed], 13.0, 1e-12);   // top and downstream face above H2
}

// A sheet pile from the ground down into the layer: its nodes are doubled but for the tip, the
// two sides share no edge, and the ground node at its head is split too.
TEST(SeepageMesh, SheetPileSplitsItsNodesButTheTip)
{
    SteadyDomain d;
    d.zones = {zone("layer", box(-5, -4, 5, 0), 1.0)};
    d.walls = {box(-6, -5, 6, -4)};
    d.thinWalls = {{Point2{0, 0}, Point2{0, -2.5}}};
    d.meshSize = 0.5;
    const SeepageMesh m = buildSeepageMesh(d);
    int onPile = 0, copies = 0;
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
    {
        const Point2& p = m.nodes[i];
        const bool pile = std::abs(p[0]) < 1e-12 && p[1] <= 1e-12 && p[1] >= -2.5 - 1e-12;
        if (pile && m.vertex[i] == int(i)) ++onPile;
        if (m.vertex[i] != int(i))
        {
            ++copies;
            EXPECT_TRUE(pile);
            EXPECT_GT(p[1], -2.5 + 1e-9); // not the tip
        }
    }
    EXPECT_EQ(copies, onPile - 1);
    EXPECT_EQ(int(m.nodes.size()) - m.vertices, copies);
    // every triangle touching the pile lies on one side of it, and only its own side's copies
    for (const auto& t : m.triangles)
    {
        double side = 0;
        for (int v : t) side += m.nodes[v][0];
        for (int v : t)
            if (std::abs(m.nodes[v][0]) < 1e-12 && m.nodes[v][1] > -2.5 + 1e-9)
                for (const auto& u : m.triangles)
                {
                    double other = 0;
                    for (int w : u) other += m.nodes[w][0];
                    if (std::find(u.begin(), u.end(), v) != u.end())
                    {
                        EXPECT_GT(side * other, 0.0);
                    }
                }
    }
    double pileLength = 0;
    for (const SeepageBoundaryEdge& e : m.boundary)
        if (e.kind == BoundaryKind::SheetPile) pileLength += std::abs(m.nodes[e.nodes[0]][1] - m.nodes[e.nodes[1]][1]);
    EXPECT_NEAR(pileLength, 5.0, 1e-12); // both sides
}

// Zones meeting at T-junctions, a sheet pile crossing a zone boundary and ending in a wall, a
// wall cutting into a zone: one conforming mesh (every edge in two triangles but on the boundary),
// the areas exact.
TEST(SeepageMesh, TJunctionsCrossingsAndCutOffs)
{
    SteadyDomain d;
    d.zones = {zone("left", box(0, 0, 4, 3), 1.0), zone("right top", box(4, 1, 8, 3), 2.0),
               zone("right bottom", box(4, 0, 8, 1), 3.0)};
    d.walls = {box(-1, -1, 9, 0), box(5.5, 2, 6.5, 4)}; // the base and a cut-off from the top
    d.thinWalls = {{Point2{2, 3.5}, Point2{2, 0.5}}, {Point2{3, 1.5}, Point2{7, 1.5}}};
    d.meshSize = 0.3;
    const SeepageMesh m = buildSeepageMesh(d);
    std::vector<double> area(3, 0.0);
    for (std::size_t t = 0; t < m.triangles.size(); ++t) area[m.zone[t]] += m.area(int(t));
    EXPECT_NEAR(area[0], 12.0, 1e-12);
    EXPECT_NEAR(area[1], 8.0 - 1.0, 1e-12); // less the cut-off's 1 x 1
    EXPECT_NEAR(area[2], 4.0, 1e-12);
    std::map<std::pair<int, int>, int> uses;
    for (const auto& t : m.triangles)
        for (int i = 0; i < 3; ++i) ++uses[{std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])}];
    int single = 0;
    for (const auto& [e, n] : uses)
    {
        EXPECT_LE(n, 2);
        single += n == 1;
    }
    EXPECT_EQ(single, int(m.boundary.size()));
    double pile = 0, wall = 0;
    for (const SeepageBoundaryEdge& e : m.boundary)
    {
        const Point2 &a = m.nodes[e.nodes[0]], &b = m.nodes[e.nodes[1]];
        const double l = std::hypot(b[0] - a[0], b[1] - a[1]);
        if (e.kind == BoundaryKind::SheetPile) pile += l;
        if (e.kind == BoundaryKind::NoFlow) wall += l;
    }
    // both sides of the piles' parts in the soil: the first from the top (y = 3) to its tip, 2.5 m;
    // the second, crossing the zone interface x = 4 below the cut-off, all its 4 m
    EXPECT_NEAR(pile, 2 * 2.5 + 2 * 4.0, 1e-9);
    EXPECT_NEAR(wall, 8.0 + 3.0, 1e-9); // the base and the cut-off's three faces in the soil
}

// ---------------------------------------------------------------------------------------------
// 1. Confined flow through a rectangle: the head is piecewise linear in x, which linear elements
// represent exactly, so the discharge is exact to the solver's tolerance (1e-10 of K H, the
// linear solves being direct): 1e-9 relative.

TEST(ConfinedRectangle, LayersInSeriesAndInParallel)
{
    const Layer layer;
    const double dH = layer.H1 - layer.H2;
    // in series: K1 on [0, 4], K2 on [4, 10]: the harmonic mean
    {
        const SteadyDomain d = layer.domain({zone("1", box(0, 0, 4, 4), 1e-3), zone("2", box(4, 0, 10, 4), 1e-4)}, 0.5);
        const FiniteElementSolution s = solveFiniteElementSeepage(d);
        const double exact = dH * layer.T / (4 / 1e-3 + 6 / 1e-4);
        EXPECT_NEAR(s.flows.reservoirInflow[0] / exact, 1.0, 1e-9);
        EXPECT_NEAR(-s.flows.reservoirInflow[1] / exact, 1.0, 1e-9);
        EXPECT_NEAR(s.discharge({{7, 0}, {7, 4}}) / exact, 1.0, 1e-9);
    }
    // in parallel: K1 below y = 1.5, K2 above: the arithmetic mean
    {
        const SteadyDomain d =
            layer.domain({zone("1", box(0, 0, 10, 1.5), 1e-3), zone("2", box(0, 1.5, 10, 4), 1e-4)}, 0.5);
        const FiniteElementSolution s = solveFiniteElementSeepage(d);
        const double exact = dH / layer.L * (1e-3 * 1.5 + 1e-4 * 2.5);
        EXPECT_NEAR(s.flows.reservoirInflow[0] / exact, 1.0, 1e-9);
        EXPECT_NEAR(s.discharge({{3, 0}, {3, 4}}) / exact, 1.0, 1e-9);
        EXPECT_LE(std::abs(s.flows.imbalance), 1e-9 * exact);
    }
}

TEST(ConfinedRectangle, AlignedAnisotropy)
{
    const Layer layer;
    for (double angle : {0.0, M_PI / 2})
    {
        SteadyZone z = zone("soil", box(0, 0, 10, 4), 1);
        z.Kmajor = 4e-4;
        z.Kminor = 1e-4;
        z.angle = angle;
        const FiniteElementSolution s = solveFiniteElementSeepage(layer.domain({z}, 0.5));
        const double Kx = angle == 0 ? z.Kmajor : z.Kminor;
        EXPECT_NEAR(s.flows.reservoirInflow[0] / (Kx * (layer.H1 - layer.H2) * layer.T / layer.L), 1.0, 1e-9);
    }
}

// Bedding at 30 deg to the layer: the head is no longer linear, and the same layer turned by 50 deg
// with its bedding (80 deg from x) must pass the same discharge. The two meshes are not rotations of
// each other, so the discharges differ by discretisation error: measured 6.8e-5 at mesh size 0.4 and
// 2.2e-6 at 0.2 (relative); asserted 2e-4 at 0.2.
TEST(ConfinedRectangle, TurningGeometryAndBeddingTogether)
{
    SteadyZone z = zone("soil", box(0, 0, 10, 4), 1);
    z.Kmajor = 4e-4;
    z.Kminor = 1e-4;
    z.angle = M_PI / 6;
    for (double h : {0.4, 0.2})
    {
        Layer a, b;
        b.turn = 50 * M_PI / 180;
        const FiniteElementSolution sa = solveFiniteElementSeepage(a.domain({z}, h));
        const FiniteElementSolution sb = solveFiniteElementSeepage(b.domain({z}, h));
        const double qa = sa.flows.reservoirInflow[0], qb = sb.flows.reservoirInflow[0];
        const double diff = std::abs(qa / qb - 1);
        std::printf("[ measured ] turned layer, mesh size %.2f: discharge %.8e vs %.8e, relative difference %.2e\n", h,
                    qa, qb, diff);
        // between the aligned bounds: Kminor < K_eff < Kmajor
        EXPECT_GT(qa, z.Kminor * 5 * 4 / 10);
        EXPECT_LT(qa, z.Kmajor * 5 * 4 / 10);
        if (h == 0.2)
        {
            EXPECT_LT(diff, 2e-4);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// 2. The rectangular dam.
//
// Charny's discharge holds for the discrete solution on any mesh. With phi = x (linear, so in the
// element space) the discrete equations give
//   sum_i x_i r_i = sum_e A_e (eps + (1 - eps) chi_e) K (dh/dx)_e,
// r_i the nodal reaction (the inflow), zero at the unknown nodes, so the left side is -L Q, Q the
// outflow at the downstream face (x = 0 upstream; base and top pass nothing). As dh/dx = dp/dx is
// constant on an element and chi_e A_e is the element integral of S(p), S the step (or the
// smoothstep of width delta), chi_e A_e (dp/dx)_e = integral over e of dF(p)/dx with F' = S; summed,
// by the divergence theorem,
//   Q L / K = eps (I_up(p) - I_down(p)) + (1 - eps) (I_up(F(p)) - I_down(F(p))),
// I the integral up a face. For the step, F(p) = p+: I_up = H1^2 / 2 and I_down = H2^2 / 2 exactly
// (p linear along the edges, a node at H2): Charny's Q = K (H1^2 - H2^2) / (2 L), but for eps times
// the integral of p over the dry part of the downstream face. The smoothstep adds
// F(0) = 3 delta / 16 all along the seepage face: Q / Charny - 1 ~ -(3 / 8) delta (E - H2) / (H1^2 - H2^2).
// The test evaluates both sides on the solution: equal to the solver's tolerance on every mesh.

namespace {

// F(p), the integral of the smoothstep from -delta to p (p+ for delta = 0)
double integratedStep(double p, double delta)
{
    if (delta == 0 || p >= delta) return std::max(p, 0.0);
    if (p <= -delta) return 0;
    const double u = (p + delta) / (2 * delta);
    return 2 * delta * (u * u * u - 0.5 * u * u * u * u);
}

// The integrals of p and F(p) up the segment x = x0, 0 <= y <= top, by Simpson's rule on 20000
// intervals (p is linear between the nodes; the kinks cost ~1e-9 m^2)
std::array<double, 2> faceIntegrals(const FiniteElementSolution& s, double x0, double top, double delta)
{
    std::array<double, 2> I{0, 0};
    const int n = 20000;
    for (int k = 0; k <= n; ++k)
    {
        const double y = top * k / n, w = (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * top / n / 3;
        const double p = s.pressureHeadAt({x0, y});
        I[0] += w * p;
        I[1] += w * integratedStep(p, delta);
    }
    return I;
}

// The discrete Charny identity's right side over its left: sum_zones L_i / K_i times the outflow at
// x = L over the face integrals
double charnyIdentity(const FiniteElementSolution& s, double L, double top, double resistance)
{
    const double eps = s.dryFactor, delta = s.saturationWidth;
    const std::array<double, 2> up = faceIntegrals(s, 0, top, delta), down = faceIntegrals(s, L, top, delta);
    const double Q = -s.flows.reservoirInflow[1] + s.flows.seepageFaceOutflow;
    return Q * resistance / (eps * (up[0] - down[0]) + (1 - eps) * (up[1] - down[1]));
}

} // namespace

TEST(RectangularDam, DischargeIsCharnysOnAnyMesh)
{
    const SeepageProblem p = rectangularDamProblem();
    for (double width : {0.0, 1e-4})
        for (double h : {0.8, 0.4, 0.2})
        {
            FiniteElementControl c;
            c.saturationWidth = width;
            const FiniteElementSolution s = solveFiniteElementSeepage(rectangularDam(h), c);
            const double q = s.flows.reservoirInflow[0];
            const double E = s.highestSeepageNode({5, 0}, {5, 10}, 1e-9), delta = s.saturationWidth;
            const double identity = charnyIdentity(s, p.L, 10, p.L / p.law.K) - 1;
            std::printf("[ measured ] dam, mesh size %.2f, delta %.0e m: Q / Charny - 1 = %.2e (delta's term "
                        "%.2e), discrete identity %.1e, imbalance %.1e of Q, %d iterations\n",
                        h, delta, q / p.charnyDischarge() - 1, -0.375 * delta * (E - p.H2) / 96, identity,
                        s.flows.imbalance / q, s.iterations);
            EXPECT_LT(std::abs(identity), 1e-7);
            // Charny's itself: within eps (the dry face's p) and delta's term
            EXPECT_NEAR(q / p.charnyDischarge(), 1.0 - 0.375 * delta * (E - p.H2) / 96, 3 * s.dryFactor);
            // what comes in leaves through the tail water and the seepage face
            EXPECT_NEAR(-s.flows.reservoirInflow[1] + s.flows.seepageFaceOutflow, q, 1e-9 * q);
            EXPECT_GT(s.flows.seepageFaceOutflow, 0.0);
        }
}

// The free surface against Baiocchi's variational inequality on 160 x 320 (its contact set is
// accurate to a cell, 0.031 m, and its surface at x = 2.5 moves 8.906, 8.885, 8.858 m on 40 x 80,
// 80 x 160, 160 x 320: towards the elements' 8.8545) and its own grid convergence.
TEST(RectangularDam, FreeSurfaceConvergesAndAgreesWithBaiocchi)
{
    const SeepageProblem p = rectangularDamProblem();
    const SteadySolution vi = solveBaiocchi(p, 160, 320);
    const std::vector<double> sizes{0.8, 0.4, 0.2, 0.1};
    std::vector<FiniteElementSolution> s;
    for (double h : sizes)
    {
        const auto t0 = std::chrono::steady_clock::now();
        s.push_back(solveFiniteElementSeepage(rectangularDam(h)));
        std::printf("[ measured ] dam, mesh size %.2f: %zu nodes, %d iterations, %.3f s, exit point %.4f m, "
                    "s(2.5) = %.5f m\n",
                    h, s.back().nodes.size(), s.back().iterations, secondsSince(t0),
                    s.back().highestSeepageNode({5, 0}, {5, 10}, 1e-9), surfaceAt(s.back(), 2.5));
    }
    auto rms = [&](const FiniteElementSolution& a, auto&& reference) {
        double sum = 0;
        const int n = 41;
        for (int k = 0; k < n; ++k)
        {
            const double x = 0.5 + 4.0 * k / (n - 1);
            const double dd = surfaceAt(a, x) - reference(x);
            sum += dd * dd;
        }
        return std::sqrt(sum / n);
    };
    // over 0.5 <= x <= 4.5 (away from the exit point's singularity) against mesh size 0.1:
    // measured 5.8e-3, 1.1e-3, 2.9e-4 m at 0.8, 0.4, 0.2, orders 2.3 and 2.0: above 1.5 asserted
    std::vector<double> err;
    for (std::size_t k = 0; k + 1 < s.size(); ++k)
        err.push_back(rms(s[k], [&](double x) { return surfaceAt(s.back(), x); }));
    for (std::size_t k = 0; k < err.size(); ++k)
        std::printf(
            "[ measured ] dam free surface, mesh size %.2f: rms difference from mesh size 0.1 %.2e m, order %.2f\n",
            sizes[k], err[k], k > 0 ? std::log2(err[k - 1] / err[k]) : std::nan(""));
    for (std::size_t k = 0; k + 1 < err.size(); ++k) EXPECT_GT(std::log2(err[k] / err[k + 1]), 1.5);
    const double toBaiocchi = rms(s.back(), [&](double x) { return vi.surfaceAt(x); });
    const double exit = s.back().highestSeepageNode({5, 0}, {5, 10}, 1e-9);
    std::printf("[ measured ] dam: rms free surface difference from Baiocchi 160 x 320 %.2e m; exit point %.4f vs "
                "%.4f m\n",
                toBaiocchi, exit, vi.exitHeight);
    EXPECT_LT(toBaiocchi, 0.031); // Baiocchi's cell
    // the exit point: the highest node held at h = y (face nodes 0.0625 apart here) against
    // Baiocchi's extrapolated one (6.22, 6.20, 6.27 m on 40 x 80, 80 x 160, 160 x 320): 0.15 m
    EXPECT_NEAR(exit, vi.exitHeight, 0.15);
}

// eps, the dry soil's conductivity factor: the water it lets through is that of the dry part (a
// fraction ~eps of the discharge), so eps = 1e-4 and 1e-6 must agree to ~1e-4 of Q and their free
// surfaces to far below the mesh size; the sharp saturation (delta = 0) moves the surface by less
// than delta; Newton and Picard find the same solution, Newton in fewer steps.
TEST(RectangularDam, DryFactorSaturationWidthAndIterationMethods)
{
    FiniteElementControl c4, c6, sharp, picard;
    c6.dryFactor = 1e-6;
    sharp.saturationWidth = 0;
    picard.method = FreeSurfaceIterationMethod::Picard;
    const SteadyDomain d = rectangularDam(0.25);
    const SeepageMesh mesh = buildSeepageMesh(d);
    const FiniteElementSolution a = solveFiniteElementSeepage(d, mesh, c4);
    const FiniteElementSolution b = solveFiniteElementSeepage(d, mesh, c6);
    const FiniteElementSolution z = solveFiniteElementSeepage(d, mesh, sharp);
    const FiniteElementSolution p = solveFiniteElementSeepage(d, mesh, picard);
    auto surfaceDifference = [](const FiniteElementSolution& u, const FiniteElementSolution& v) {
        double worst = 0;
        for (double x = 0.25; x < 5; x += 0.25) worst = std::max(worst, std::abs(surfaceAt(u, x) - surfaceAt(v, x)));
        return worst;
    };
    double heads = 0;
    for (std::size_t i = 0; i < a.head.size(); ++i) heads = std::max(heads, std::abs(a.head[i] - p.head[i]));
    const double qa = a.flows.reservoirInflow[0], qb = b.flows.reservoirInflow[0], qp = p.flows.reservoirInflow[0];
    std::printf("[ measured ] dam 0.25: eps 1e-4 vs 1e-6: discharge %.2e, surface %.2e m; delta %.0e m vs 0: surface "
                "%.2e m; Newton %d, Picard %d iterations, heads differ by %.1e m\n",
                qa / qb - 1, surfaceDifference(a, b), a.saturationWidth, surfaceDifference(a, z), a.iterations,
                p.iterations, heads);
    EXPECT_NEAR(qa / qb, 1.0, 1e-4);
    EXPECT_LT(surfaceDifference(a, b), 1e-3);
    EXPECT_LT(surfaceDifference(a, z), a.saturationWidth);
    EXPECT_NEAR(qp / qa, 1.0, 1e-9);
    EXPECT_LT(heads, 1e-6); // both converged to 1e-10 of K H in the residual
    EXPECT_LT(a.iterations, p.iterations);
}

// The fields and what is derived from them, on the dam.
TEST(RectangularDam, FieldsSectionsAndStreamFunction)
{
    const FiniteElementSolution s = solveFiniteElementSeepage(rectangularDam(0.2));
    const double Q = s.flows.reservoirInflow[0];
    EXPECT_NEAR(s.headAt({0, 3.3}), 10.0, 1e-12);        // upstream face: the reservoir's level
    EXPECT_NEAR(s.pressureHeadAt({5, 1.0}), 1.0, 1e-12); // hydrostatic under the tail water
    EXPECT_NEAR(s.pressureHeadAt({5, 3.0}), 0.0, 1e-12); // on the seepage face
    EXPECT_LT(s.pressureHeadAt({4.5, 9.5}), 0.0);        // dry
    EXPECT_EQ(s.velocityAt({4.5, 9.5})[0], 0.0);
    EXPECT_TRUE(std::isnan(s.headAt({6, 1}))); // outside
    // sections: q.n over their saturated part; the discrete flux is continuous only weakly, so the
    // sections scatter about Q (measured: within 0.1 %)
    double worst = 0;
    for (double x : {0.5, 1.5, 2.5, 3.5, 4.5})
        worst = std::max(worst, std::abs(s.discharge({{x, 0}, {x, 10}}) / Q - 1));
    // the stream function: Q between the base and the free surface
    auto psiAt = [&](const Point2& x) {
        std::array<double, 3> l;
        const int t = s.locator.locate(s.nodes, s.triangles, x, l);
        const auto& n = s.triangles[t];
        return l[0] * s.streamFunction[n[0]] + l[1] * s.streamFunction[n[1]] + l[2] * s.streamFunction[n[2]];
    };
    const double dpsi = psiAt({2.5, surfaceAt(s, 2.5) - 1e-9}) - psiAt({2.5, 0});
    std::printf("[ measured ] dam 0.2: sections' discharge within %.2e of Q; psi(surface) - psi(base) at x = 2.5: "
                "%.5f Q; seepage condition violated by %.1e\n",
                worst, dpsi / Q, s.seepageViolation);
    EXPECT_LT(worst, 0.01);
    EXPECT_NEAR(dpsi / Q, 1.0, 0.01);
    for (std::size_t i = 0; i < s.nodes.size(); ++i)
    {
        if (s.condition[i] == NodeCondition::Exposed)
        {
            EXPECT_LE(s.pressureHead[i], 1e-8 * 10);
        }
        if (s.seepageActive[i])
        {
            EXPECT_EQ(s.pressureHead[i], 0.0);
        }
    }
    EXPECT_LT(s.residual, 1e-10);
    EXPECT_LE(s.seepageViolation, 1e-8);
}

TEST(RectangularDam, NotConvergedIsAnError)
{
    FiniteElementControl c;
    c.maxIterations = 2;
    EXPECT_THROW(solveFiniteElementSeepage(rectangularDam(0.5), c), std::runtime_error);
}

// ---------------------------------------------------------------------------------------------
// 3. Kozeny's flow into a horizontal drain (Kozeny 1931; Harr 1962 ch. 3; Polubarinova-Kochina
// 1962 ch. VII): an impervious base y = 0, x > 0, continued by a free-draining one (the drain),
// x < 0; the soil above, fed from upstream (x -> infinity).
//
// Derivation. With z = x + i y and the principal square root (cut along the drain),
//   h = Re(A sqrt(z)) = A a,   sqrt(z) = a + i b,   x = a^2 - b^2,  y = 2 a b,
// is harmonic, and on the drain (z < 0) a = 0, so h = 0 = y: atmospheric pressure. A b is its
// conjugate, the stream function over -K: the streamlines b = const are the parabolas
// x = y^2 / (4 b^2) - b^2, b = 0 the base x > 0. On the streamline b = A / 2, y = 2 a b = A a = h:
// zero pressure, the free surface,
//   x = (y^2 - y0^2) / (2 y0),   y0 = A^2 / 2  (its height above the drain's edge),
// the parabola with its focus at the drain's edge, meeting the drain at x = -y0 / 2; the discharge
// between the base and it is K A (A / 2 - 0) = K y0. The equipotentials a = const,
//   x = a^2 - y^2 / (4 a^2),
// are the confocal parabolas opening the other way: with one of them, a = H / A, as the upstream face
// under a reservoir at level H, the closed form holds exactly in the truncated domain (face and free
// surface meet at y = h = H, x = d = a^2 - H^2 / (4 a^2), so y0 = sqrt(d^2 + H^2) - d). Here A = 2
// (y0 = 2) and H = 6: the face x = 9 - y^2 / 36 from (9, 0) to (8, 6), Q = 2 K.

namespace {

SteadyDomain kozeny(double meshSize, double K)
{
    SteadyDomain d;
    // the face continued above the level to the top of the soil at y = 8, in 128 chords (sagitta
    // below 1e-4 m); the soil reaches back over the drain to x = -3
    std::vector<Point2> poly{{-3, 0}, {0, 0}, {9, 0}};
    const int n = 128;
    for (int k = 1; k <= n; ++k)
    {
        const double y = 8.0 * k / n;
        poly.push_back({9 - y * y / 36, y});
    }
    poly.push_back({-3, 8});
    d.zones = {zone("soil", poly, K)};
    d.walls = {box(0, -1, 10, 0)};
    d.drains = {{"drain", box(-4, -1, 0, 0)}};
    d.reservoirs = {{"reservoir", 6.0}};
    d.reservoirAt = [](const Point2& p) { return p[0] > 0 && p[1] <= 6 ? 0 : -1; };
    d.meshSize = meshSize;
    // finer towards the drain's edge, where the head goes as r^(1/2)
    d.meshSizeAt = [meshSize](const Point2& p) { return std::max(0.02 * meshSize, 0.25 * std::hypot(p[0], p[1])); };
    return d;
}

} // namespace

// Measured at mesh sizes 0.4, 0.2, 0.1 (graded to 1/50 of that at the drain's edge): discharge
// errors 3.7e-4, 2.9e-4, 1.8e-4 (3.1e-4, 2.4e-4, 1.2e-4 at eps = 1e-6: the dry soil's leakage is
// 6e-5 of it), largest free surface errors 13, 8.0, 2.2 mm over -0.9 <= x <= 7.9 (largest near the
// drain, where the surface turns vertical): asserted 5e-4, and 20 mm, 5 mm at 0.1.
TEST(Kozeny, DischargeAndFreeSurfaceOfTheParabolicSolution)
{
    const double K = 1e-4, y0 = 2;
    for (double h : {0.4, 0.2, 0.1})
    {
        const auto t0 = std::chrono::steady_clock::now();
        const FiniteElementSolution s = solveFiniteElementSeepage(kozeny(h, K));
        const double time = secondsSince(t0);
        const double q = s.flows.reservoirInflow[0];
        double worst = 0;
        for (double x = -0.9; x <= 7.9; x += 0.1)
            worst = std::max(worst, std::abs(surfaceAt(s, x) - std::sqrt(y0 * y0 + 2 * y0 * x)));
        std::printf("[ measured ] Kozeny, mesh size %.2f: %zu nodes, %d iterations, %.3f s: Q / K y0 - 1 = %.2e, "
                    "drain %.2e, seepage face %.1e of K y0, largest free surface error %.2e m\n",
                    h, s.nodes.size(), s.iterations, time, q / (K * y0) - 1, s.flows.drainOutflow[0] / (K * y0) - 1,
                    s.flows.seepageFaceOutflow / (K * y0), worst);
        EXPECT_NEAR(q / (K * y0), 1.0, 5e-4);
        EXPECT_NEAR(s.flows.drainOutflow[0] / q, 1.0, 1e-8);
        EXPECT_LE(std::abs(s.flows.imbalance), 1e-9 * q);
        EXPECT_LT(worst, h < 0.15 ? 0.005 : 0.02);
    }
}

// ---------------------------------------------------------------------------------------------
// 4. A sheet pile of depth d in a pervious layer of thickness T on an impervious base, the head
// H1 upstream and H2 downstream on the ground (Polubarinova-Kochina 1962 ch. II; Harr 1962 ch. 5).
//
// Derivation: by antisymmetry the plane x = 0 below the tip is the equipotential (H1 + H2) / 2. The
// downstream half, 0 < x, -T < y < 0, goes to the upper half plane by s = -cosh(pi z / T): the
// ground to s < -1, the pile to -1 < s < s_t = -cos(pi d / T), the plane below the tip to
// s_t < s < 1, the base to s > 1. W(s) = integral from -1 to s of dt / sqrt((t + 1)(t - s_t)(t - 1))
// maps it onto a rectangle: the ground and the plane below the tip are its opposite sides
// Re W = 0 and Re W = W1, W1 = integral from -1 to s_t = sqrt(2) K(lambda) (t = -1 + (s_t + 1) sin^2),
// lambda^2 = (s_t + 1) / 2 = sin^2(pi d / (2 T)), its height W2 = integral from s_t to 1 = sqrt(2) K(lambda'),
// lambda'^2 = 1 - lambda^2. The head is linear in Re W, so
//   Q = K (dH / 2) W2 / W1 = K dH K(lambda') / (2 K(lambda)),   lambda = sin(pi d / (2 T))
// (Harr's result; d -> 0: Q -> infinity, d -> T: Q -> 0; d = T / 2: Q = K dH / 2), and on the
// downstream ground the exit gradient -dh/dy = |dh/dz| = (dH / 2) / W1 |dW/ds| |ds/dz| is
//   i(x) = pi dH / (2 sqrt(2) T K(lambda) sqrt(cosh(pi x / T) - cos(pi d / T))),
// at the pile i(0) = pi dH / (4 T lambda K(lambda)) (-> dH / (pi d), Harr's infinite depth, as
// T -> infinity). The pile's foot on the ground is a right-angled corner between a no-flow and a
// constant-head side, where the head is regular; the tip goes as r^(1/2).

namespace {

double ellipticK(double k) { return gsl_sf_ellint_Kcomp(k, GSL_PREC_DOUBLE); }

// A layer of depth T under the ground y = 0 from x = -halfLength to halfLength, on an impervious
// base and closed at its ends, under two reservoirs (levels 2 and 1 m): upstream over x < 0,
// downstream over x > 0, except where `covered` (a structure on the ground) says the ground is dry.
template<class Covered>
SteadyDomain layerUnderReservoirs(double T, double halfLength, double meshSize, Covered covered)
{
    SteadyDomain dom;
    dom.zones = {zone("layer", box(-halfLength, -T, halfLength, 0), 1e-5)};
    dom.walls = {box(-halfLength - 1, -T - 1, halfLength + 1, -T), box(-halfLength - 1, -T - 1, -halfLength, 3),
                 box(halfLength, -T - 1, halfLength + 1, 3)};
    dom.reservoirs = {{"upstream", 2.0}, {"downstream", 1.0}};
    dom.reservoirAt = [covered](const Point2& p) { return p[1] > 0 && !covered(p) ? (p[0] < 0 ? 0 : 1) : -1; };
    dom.meshSize = meshSize;
    return dom;
}

SteadyDomain sheetPile(double d, double T, double halfLength, double meshSize, double tipSize)
{
    SteadyDomain dom = layerUnderReservoirs(T, halfLength, meshSize, [](const Point2&) { return false; });
    dom.thinWalls = {{Point2{0, 0}, Point2{0, -d}}};
    // graded towards the tip and the pile's foot on the ground
    dom.meshSizeAt = [=](const Point2& p) {
        return tipSize + 0.2 * std::min(std::hypot(p[0], p[1] + d), std::hypot(p[0], p[1]));
    };
    return dom;
}

// Solves domainAt(scale) on the meshes of scales 4, 2 and 1 (each twice as fine as the one
// before): each conserves its flow (no imbalance, the second reservoir takes what the first gives)
// and the discharge's error against exactQ falls at first order, by 0.7 or more per halving (the
// singular corners' r^(1/2) on a linearly graded mesh), to within `finest` on the finest. Calls
// each(scale, solution, Q / exactQ - 1, seconds the solve took) for what a flow checks besides.
template<class DomainAt, class Each>
void expectFirstOrderDischarge(double exactQ, double finest, const DomainAt& domainAt, const Each& each,
                               const std::string& label)
{
    std::vector<double> qErr;
    for (double scale : {4.0, 2.0, 1.0})
    {
        const SteadyDomain dom = domainAt(scale);
        const auto t0 = std::chrono::steady_clock::now();
        const FiniteElementSolution s = solveFiniteElementSeepage(dom);
        const double time = secondsSince(t0);
        const double q = s.flows.reservoirInflow[0];
        qErr.push_back(std::abs(q / exactQ - 1));
        each(scale, s, q / exactQ - 1, time);
        EXPECT_LE(std::abs(s.flows.imbalance), 1e-9 * q) << label;
        EXPECT_NEAR(-s.flows.reservoirInflow[1], q, 1e-9 * q) << label;
    }
    EXPECT_GT(std::log2(qErr[0] / qErr[1]), 0.7) << label;
    EXPECT_GT(std::log2(qErr[1] / qErr[2]), 0.7) << label;
    EXPECT_LT(qErr.back(), finest) << label;
}

} // namespace

// The layer reaches 4 T either side: the far field's slowest mode decays as exp(-pi |x| / (2 T)),
// its reflection off the ends changes Q by ~exp(-pi 4 T / T) = 3e-6. Meshes: 2, 1, 0.5 m graded to
// 0.04, 0.02, 0.01 m at the tip and at the pile's foot. Measured: Q errors 3.7e-3, 2.1e-3, 1.1e-3
// (d = T / 2) and 3.8e-3, 2.2e-3, 1.3e-3 (d = T / 4); the exit gradient of the edge next to the pile
// against the exact one at its midpoint 1.8e-3 and 2.3e-3 on the finest, its mean over the first
// metre 1.9e-3 and 2.6e-3: asserted 2e-3, 2e-2 and 5e-3 there.
TEST(SheetPile, DischargeAndExitGradientOfTheConformalMap)
{
    const double T = 10, K = 1e-5, dH = 1;
    for (double d : {5.0, 2.5})
    {
        const double lambda = std::sin(M_PI * d / (2 * T));
        const double exactQ = K * dH * ellipticK(std::sqrt(1 - lambda * lambda)) / (2 * ellipticK(lambda));
        auto exitGradient = [&](double x) {
            return M_PI * dH /
                   (2 * std::sqrt(2.0) * T * ellipticK(lambda) *
                    std::sqrt(std::cosh(M_PI * x / T) - std::cos(M_PI * d / T)));
        };
        if (d == 5.0)
        {
            EXPECT_NEAR(exactQ, 0.5 * K * dH, 1e-15);
        }
        EXPECT_NEAR(exitGradient(0), M_PI * dH / (4 * T * lambda * ellipticK(lambda)), 1e-12);
        const auto domainAt = [&](double scale) { return sheetPile(d, T, 4 * T, 0.5 * scale, 0.01 * scale); };
        const auto each = [&](double scale, const FiniteElementSolution& s, double qError, double time) {
            const std::vector<BoundaryGradient> g = s.exitGradient({{0, 0}, {4 * T, 0}});
            ASSERT_FALSE(g.empty());
            // the first edge next to the pile, against the exact gradient at its midpoint; and the
            // mean over the first metre
            const double first = g[0].normal / exitGradient(g[0].distance) - 1;
            double sum = 0, exact = 0;
            for (const BoundaryGradient& e : g)
            {
                if (e.distance > 1.0) break;
                const double l = std::hypot(e.b[0] - e.a[0], e.b[1] - e.a[1]);
                sum += e.normal * l;
                exact += exitGradient(e.distance) * l;
            }
            std::printf("[ measured ] sheet pile d/T = %.2f, mesh %.2f (tip %.3f): %zu nodes, %.3f s: Q / exact - 1 = "
                        "%.2e; exit gradient %.5f at x = %.4f: %.2e, over the first metre %.2e\n",
                        d / T, 0.5 * scale, 0.01 * scale, s.nodes.size(), time, qError, g[0].normal, g[0].distance,
                        first, sum / exact - 1);
            if (scale == 1.0)
            {
                EXPECT_LT(std::abs(first), 0.02);
                EXPECT_LT(std::abs(sum / exact - 1), 5e-3);
            }
        };
        // first order in the mesh size (the tip's r^(1/2) on a linearly graded mesh): measured
        // 0.83 to 0.93 per halving, asserted 0.7
        expectFirstOrderDischarge(exactQ, 2e-3, domainAt, each, "d = " + std::to_string(d));
    }
}

// A flat-bottomed weir of width 2 b on the same layer (no pile): the conformal map of the strip
// gives Q = K dH K(lambda') / (2 K(lambda)), lambda = tanh(pi b / (2 T)) (Harr 1962, the structure
// on a pervious layer of finite depth), the weir's heel and toe singular as the pile's tip
// (r^(1/2) in the head: the ground changes from constant head to no flow). The layer again reaches
// 4 T beyond the weir either side. Meshes 2, 1, 0.5 m graded to 0.04, 0.02, 0.01 m at the two
// corners. This is what seepPotentialFoam reads the SPH's confined flows against (docs/accuracy.md,
// "Sheet pile in a layer": the weir on the sheet pile's layer, 0.05156 m2/s).
namespace {

SteadyDomain weir(double b, double T, double halfLength, double meshSize, double cornerSize)
{
    SteadyDomain dom =
        layerUnderReservoirs(T, halfLength + b, meshSize, [b](const Point2& p) { return std::abs(p[0]) <= b; });
    dom.walls.push_back(box(-b, 0, b, 3));
    dom.meshSizeAt = [=](const Point2& p) {
        return cornerSize + 0.2 * std::min(std::hypot(p[0] + b, p[1]), std::hypot(p[0] - b, p[1]));
    };
    return dom;
}

} // namespace

// Measured: Q errors 4.0e-3, 2.3e-3, 1.3e-3 (b = T / 4) and 5.8e-3, 3.5e-3, 2.0e-3 (b = T / 10: the
// corners' singularities nearer each other), first order as the pile's; asserted 0.7 per halving
// as there, and 3e-3 on the finest (the narrower weir's error at that order).
TEST(Weir, DischargeOfTheConformalMap)
{
    const double T = 10, K = 1e-5, dH = 1;
    for (double b : {2.5, 1.0})
    {
        const double lambda = std::tanh(M_PI * b / (2 * T));
        const double exactQ = K * dH * ellipticK(std::sqrt(1 - lambda * lambda)) / (2 * ellipticK(lambda));
        expectFirstOrderDischarge(
            exactQ, 3e-3, [&](double scale) { return weir(b, T, 4 * T, 0.5 * scale, 0.01 * scale); },
            [&](double scale, const FiniteElementSolution& s, double qError, double) {
                std::printf("[ measured ] weir b/T = %.2f, mesh %.2f (corners %.3f): %zu nodes: Q / exact - 1 = %.2e\n",
                            b / T, 0.5 * scale, 0.01 * scale, s.nodes.size(), qError);
            },
            "b = " + std::to_string(b));
    }
}

// ---------------------------------------------------------------------------------------------
// 5. The Ergun law in the rectangular dam (the paper's, docs/model.md: K = 3.27 m/s, b = 700 / 9.81
// s^2/m^2) against the trial surface method, which converges at first order in its discharge
// (1.01341, 1.01524, 1.01615 m^2/s on 10 x 20, 20 x 40, 40 x 80): Richardson's extrapolation 1.0171.

TEST(ErgunDam, DischargeAgreesWithTheTrialSurfaceMethod)
{
    const SeepageProblem p = rectangularDamProblem(3.27, 700.0 / 9.81);
    const SteadySolution m20 = solveMappedFreeSurface(p, 20, 40, {});
    const SteadySolution m40 = solveMappedFreeSurface(p, 40, 80, {});
    const double extrapolated = 2 * m40.discharge - m20.discharge;
    for (double h : {0.4, 0.2, 0.1})
    {
        const auto t0 = std::chrono::steady_clock::now();
        const FiniteElementSolution s = solveFiniteElementSeepage(rectangularDam(h, 3.27, 700.0 / 9.81));
        const double time = secondsSince(t0);
        const double q = s.flows.reservoirInflow[0];
        std::printf("[ measured ] Ergun dam, mesh size %.2f: %zu nodes, %d iterations, %.3f s: Q = %.5f, / trial "
                    "surface extrapolated - 1 = %.2e, / 40 x 80 - 1 = %.2e; s(2.5) = %.4f vs %.4f, exit %.3f vs %.3f\n",
                    h, s.nodes.size(), s.iterations, time, q, q / extrapolated - 1, q / m40.discharge - 1,
                    surfaceAt(s, 2.5), m40.surfaceAt(2.5), s.highestSeepageNode({5, 0}, {5, 10}, 1e-9), m40.exitHeight);
        // within the trial surface's own uncertainty: its last refinement moved it by 9e-4
        EXPECT_NEAR(q / extrapolated, 1.0, 1e-3);
        EXPECT_NEAR(surfaceAt(s, 2.5), m40.surfaceAt(2.5), 0.01);
        EXPECT_LE(std::abs(s.flows.imbalance), 1e-9 * q);
    }
}

// ---------------------------------------------------------------------------------------------
// 6. Zoned dams.
//
// Charny's identity extends to zones in series: for K = K(x) (vertical interfaces, aligned
// anisotropy with K_xx(x)), the discharge through a column is Q = -K_xx(x) dG/dx, G(x) the integral
// of p+ up the column (q_x = -K_xx dp/dx where the soil is wet, 0 where dry, and p+ = 0 there), G
// continuous, so Q sum_i L_i / K_i = G(0) - G(L) = (H1^2 - H2^2) / 2. The discrete solution keeps it
// as in section 2, with phi(x) = integral of dx / K_xx (piecewise linear, kinks on the interfaces,
// which are mesh lines): exact to delta's 3 delta / 16 (E - H2) term and the solver's tolerance.

TEST(ZonedRectangle, ZonesInSeriesKeepCharnysDischarge)
{
    SteadyDomain d = rectangularDam(0.2);
    SteadyZone up = zone("upstream shell", box(0, 0, 1.5, 10), 0.1), core = zone("core", box(1.5, 0, 3, 10), 0.04),
               down = zone("downstream shell", box(3, 0, 5, 10), 0.2);
    down.Kminor = 0.05; // aligned anisotropy: K_xx = Kmajor
    d.zones = {up, core, down};
    const FiniteElementSolution s = solveFiniteElementSeepage(d);
    const double resistance = 1.5 / 0.1 + 1.5 / 0.04 + 2 / 0.2;
    const double identity = charnyIdentity(s, 5, 10, resistance) - 1;
    const double q = s.flows.reservoirInflow[0], charny = (100 - 4) / (2 * resistance);
    std::printf("[ measured ] zoned rectangle: Q / generalised Charny - 1 = %.2e, discrete identity %.1e, %d "
                "iterations\n",
                q / charny - 1, identity, s.iterations);
    EXPECT_LT(std::abs(identity), 1e-7);
    EXPECT_NEAR(q / charny, 1.0, 1e-4); // eps's and delta's terms, as in the dam
}

// A trapezoidal dam (slopes 1 : 2.5, 10 m high, 60 m wide at the base) with a central core of a
// lower conductivity and a toe drain, the reservoir at 9 m. Checks: it converges; water is
// conserved; the toe drain takes all the water (none leaves through the downstream slope); the
// head stays below the reservoir's level (maximum principle); and the discharge is below the bound
// Charny's identity gives between the column x_w = 22.5 (where the water level meets the upstream
// slope; p <= 9 - y there since h <= 9) and the drain's edge x_d = 48 (G >= 0): every column in
// between is closed at the base and dry at the top, so
//   Q integral from x_w to x_d of dx / K(x) = G(x_w) - G(x_d) <= 9^2 / 2.
// A lower core conductivity passes less water.
TEST(ZonedTrapezoid, CoreAndToeDrain)
{
    auto dam = [](double Kcore, double meshSize) {
        SteadyDomain d;
        d.zones = {zone("upstream shell", {{0, 0}, {26, 0}, {26, 10}, {25, 10}}, 1e-4),
                   zone("core", box(26, 0, 34, 10), Kcore),
                   zone("downstream shell", {{34, 0}, {60, 0}, {35, 10}, {34, 10}}, 1e-4)};
        d.walls = {box(-1, -1, 61, 0)};
        d.drains = {{"toe drain", box(48, 0, 62, 1.5)}};
        d.reservoirs = {{"reservoir", 9.0}};
        d.reservoirAt = [](const Point2& p) { return p[0] < 30 && p[1] <= 9 ? 0 : -1; };
        d.meshSize = meshSize;
        return d;
    };
    double previous = 1;
    for (double Kcore : {1e-4, 1e-5})
        for (double h : {1.0, 0.5})
        {
            const auto t0 = std::chrono::steady_clock::now();
            const FiniteElementSolution s = solveFiniteElementSeepage(dam(Kcore, h));
            const double time = secondsSince(t0);
            const double q = s.flows.reservoirInflow[0];
            const double bound = 40.5 / (3.5 / 1e-4 + 8 / Kcore + 14 / 1e-4);
            double hmax = -1e300;
            for (double v : s.head) hmax = std::max(hmax, v);
            std::printf("[ measured ] zoned trapezoid, core K %.0e, mesh size %.1f: %zu nodes, %d iterations, %.3f s: "
                        "Q = %.4e (%.3f of the bound), drain %.3e of Q, slope %.1e of Q, imbalance %.1e, highest head "
                        "%.6f\n",
                        Kcore, h, s.nodes.size(), s.iterations, time, q, q / bound, s.flows.drainOutflow[0] / q,
                        s.flows.seepageFaceOutflow / q, s.flows.imbalance / q, hmax);
            EXPECT_LE(std::abs(s.flows.imbalance), 1e-9 * q);
            EXPECT_NEAR(s.flows.drainOutflow[0] / q, 1.0, 1e-6);
            EXPECT_LT(q, bound);
            EXPECT_LT(hmax, 9.0 + 1e-3);
            if (h == 0.5)
            {
                if (Kcore < 1e-4)
                {
                    EXPECT_LT(q, previous);
                }
                previous = q;
            }
        }
}
