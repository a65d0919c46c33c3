/*---------------------------------------------------------------------------*\
Description
    Walls thinner than the kernel support, down to a line: sheet piles, cut-off walls, thin
    partitions (blocks/SheetPileBlock.C). A thin wall is a set of straight segments. Two things
    make it impermeable, on either side:

    Sight. No particle sees through a segment: a pair (a, b) whose joining segment crosses a thin
    wall takes no part in any sum, the water's pair pass, the dummy walls' pressure and the point
    samples (probes, sections) alike. The soil is seen through it: a sheet pile driven into a soil
    leaves the soil on both sides, and the drag of the water beside it is the soil's.

    Mirror images where the wall hides the view. Where a particle a within reach of a segment
    looks through it, its kernel would be cut short; the pass fills what the segment hides with
    the mirror images across the segment's line of the particles a sees, water and dummy walls
    (Colagrossi and Landrini 2003's mirror particles, here per pair): the image b' of a neighbour b
    counts where a sees b and the line a-b' crosses the segment. The image has b's mass and
    density, b's pressure continued hydrostatically to where it stands, p_b + rho_b g . (x_b' -
    x_b) (a no-flow wall: dp/dn = rho g . n, as the dummy walls' extrapolation, walls/
    WallPressure.H), b's velocity with its normal component reversed (no flow through the wall; the
    continuity sees no spurious expansion of water moving along it) and reversed whole for the
    viscous term (no slip, as a dummy wall shows). Beside the wall a sees the images of its own
    side's water, as the mirror of an ordinary wall's lattice; round the tip it sees, behind the
    pile, the images of the water it sees below the tip, so the kernel is whole wherever a is
    (fixed dummies beside the line, tried first, leave the view from round the tip either empty or
    full of water at rest: a head dip, or a cavity, at the tip).

    An end of a segment on an ordinary dummy wall (within dp of one of its particles: a pile on
    an impervious base, a partition from a wall) is carried on into that wall by the support, for
    sight: the base's dummies under one side are seen by that side's water only, and the corner
    between pile and base is filled, through the pile, with the images of that side's base.

    Kinematics. The wall is given a thickness for the water's motion, a band of half-width dp/4
    round the line (the water at rest stands dp/2 from it). A step that takes a particle across a
    segment is undone (the particle stays where the step began), and one that ends in the band is
    stopped at its edge, on the side the step began, round the tip too; either way the particle's
    velocity into the wall is removed, as WallContact.H does for a dummy wall's cells, and it is
    counted (the log's `kept off sheet piles`). Without the band, water pressed against the
    line near the tip creeps onto it in ever shorter steps, and a particle on the line belongs to
    neither side.

    Crossing test: segments p-q and a-b cross where p and q lie on opposite sides of the line a-b
    (a point on the line counts on the side the normal points to) and a and b lie on opposite
    sides of p-q or on it. A pair passing exactly through the tip is cut (both of its particles
    see it so).
\*---------------------------------------------------------------------------*/
#pragma once

#include "CellList.H"
#include "Particles.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace seep {

template<int D>
struct ThinWalls
{
    struct Segment
    {
        Vec<D> a, b;
        Vec<D> n;              // unit normal, (b - a) turned a quarter anticlockwise
        Vec<D> lo, hi;         // bounds
        Vec<D> sightA, sightB; // the ends for sight: a and b, carried into a wall they stand on
    };

    std::vector<Segment> segments;
    std::vector<char> fluidNear; // per water particle at the last rate evaluation: within reach of a segment
    std::vector<char> wallNear;  // per ordinary wall dummy: within reach of a segment (walls are fixed)
    double reach = 0.0;          // the kernel support

private:
    double dp_ = 0.0;

public:
    bool empty() const { return segments.empty(); }

    // The segments ((x0 y0) (x1 y1) each).
    void build(const std::vector<std::array<Vec<D>, 2>>& lines, double dp)
    {
        segments.clear();
        for (const auto& l : lines)
        {
            Segment s;
            s.a = l[0];
            s.b = l[1];
            const Vec<D> t = (s.b - s.a).normalized();
            s.n = Vec<D>::Zero();
            s.n[0] = -t[1];
            s.n[1] = t[0];
            s.sightA = s.a;
            s.sightB = s.b;
            s.lo = s.a.cwiseMin(s.b);
            s.hi = s.a.cwiseMax(s.b);
            segments.push_back(s);
        }
        dp_ = dp;
    }

    // Carries the ends that stand on an ordinary wall into it and marks the ordinary walls within
    // `support` of a segment (both fixed: once, at the start).
    void setUp(const WallParticles<D>& walls, double support)
    {
        reach = support;
        const double dp = dp_;
        const auto onWall = [&](const Vec<D>& end) {
            for (const auto& x : walls.x)
                if ((x - end).squaredNorm() <= dp * dp) return true;
            return false;
        };
        for (Segment& s : segments)
        {
            const Vec<D> t = (s.b - s.a).normalized();
            s.sightA = onWall(s.a) ? Vec<D>(s.a - support * t) : s.a;
            s.sightB = onWall(s.b) ? Vec<D>(s.b + support * t) : s.b;
            s.lo = s.sightA.cwiseMin(s.sightB);
            s.hi = s.sightA.cwiseMax(s.sightB);
        }
        wallNear.assign(walls.size(), 0);
        for (std::size_t i = 0; i < walls.size(); ++i) wallNear[i] = near(walls.x[i]);
    }

    // The image of x across the line of segment k.
    Vec<D> mirror(const Vec<D>& x, std::size_t k) const
    {
        const Segment& s = segments[k];
        return x - (2.0 * (x - s.a).dot(s.n)) * s.n;
    }
    // v with its component along segment k's normal reversed.
    Vec<D> reflect(const Vec<D>& v, std::size_t k) const
    {
        const Vec<D>& n = segments[k].n;
        return v - (2.0 * v.dot(n)) * n;
    }

    // Whether x is within the support of segment k (as carried into walls).
    bool nearSegment(const Vec<D>& x, std::size_t k) const
    {
        const Segment& s = segments[k];
        if (((x - s.lo).array() < -reach).any() || ((x - s.hi).array() > reach).any()) return false;
        const Vec<D> ab = s.sightB - s.sightA;
        const double u = std::clamp((x - s.sightA).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        return (x - (s.sightA + u * ab)).squaredNorm() < reach * reach;
    }
    // Whether x is within the support of a segment (only such points can see across one).
    bool near(const Vec<D>& x) const
    {
        for (std::size_t k = 0; k < segments.size(); ++k)
            if (nearSegment(x, k)) return true;
        return false;
    }

    template<class Positions>
    void markNear(const Positions& x)
    {
        const long n = long(x.size());
        fluidNear.resize(std::size_t(n));
#pragma omp parallel for schedule(static)
        for (long i = 0; i < n; ++i) fluidNear[std::size_t(i)] = near(x[std::size_t(i)]);
    }

    // Whether p-q crosses segment k.
    bool crosses(const Vec<D>& p, const Vec<D>& q, std::size_t k) const
    {
        const auto cross = [](const Vec<D>& u, const Vec<D>& v) { return u[0] * v[1] - u[1] * v[0]; };
        const Segment& s = segments[k];
        if ((p.cwiseMax(q).array() < s.lo.array()).any() || (p.cwiseMin(q).array() > s.hi.array()).any()) return false;
        const Vec<D> ab = s.sightB - s.sightA;
        const double d1 = cross(ab, p - s.sightA), d2 = cross(ab, q - s.sightA);
        if ((d1 >= 0.0) == (d2 >= 0.0)) return false;
        const Vec<D> pq = q - p;
        const double d3 = cross(pq, s.sightA - p), d4 = cross(pq, s.sightB - p);
        return (d3 <= 0.0 && d4 >= 0.0) || (d3 >= 0.0 && d4 <= 0.0);
    }
    // The segment that p-q crosses (the first of them), or -1.
    int crossed(const Vec<D>& p, const Vec<D>& q) const
    {
        for (std::size_t k = 0; k < segments.size(); ++k)
            if (crosses(p, q, k)) return int(k);
        return -1;
    }
    bool blocks(const Vec<D>& p, const Vec<D>& q) const { return crossed(p, q) >= 0; }

    // After a step of water particle i from x0 to x: undone across the segment it crossed (back
    // to x0), or stopped at the edge of the band round a segment it ended in; the velocities'
    // components into the wall removed. True if it was.
    template<class Fluid>
    bool keepFrom(Fluid& f, std::size_t i) const
    {
        const auto stopInto = [&](const Vec<D>& u) { // u: the unit vector out of the wall
            const auto stop = [&](Vec<D>& v) {
                const double into = v.dot(u);
                if (into < 0.0) v -= into * u;
            };
            stop(f.v[i]);
            stop(f.v0[i]); // the Verlet scheme's next step starts from v0 (VerletIntegrator.H)
        };
        const int k = crossed(f.x0[i], f.x[i]);
        if (k >= 0)
        {
            const Segment& s = segments[std::size_t(k)];
            f.x[i] = f.x0[i];
            stopInto(sideOf(f.x0[i], s) * s.n);
            return true;
        }
        const double band = 0.25 * dp_;
        for (const Segment& s : segments)
        {
            const Vec<D> ab = s.b - s.a;
            const double u = std::clamp((f.x[i] - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
            const Vec<D> closest = s.a + u * ab;
            const Vec<D> off = f.x[i] - closest;
            const double d = off.norm();
            if (d >= band) continue;
            // out along the normal of the side the step began on, or radially round an end
            const Vec<D> out =
                (u > 0.0 && u < 1.0) || d < 1e-9 * dp_ ? Vec<D>(sideOf(f.x0[i], s) * s.n) : Vec<D>(off / d);
            f.x[i] = closest + band * out;
            stopInto(out);
            return true;
        }
        return false;
    }

private:
    // +1 on the side the normal points to (and on the line), -1 on the other.
    static double sideOf(const Vec<D>& p, const Segment& s)
    {
        const Vec<D> ab = s.b - s.a;
        return ab[0] * (p[1] - s.a[1]) - ab[1] * (p[0] - s.a[0]) >= 0.0 ? 1.0 : -1.0;
    }
};

} // namespace seep
