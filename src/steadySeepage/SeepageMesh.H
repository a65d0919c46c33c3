/*---------------------------------------------------------------------------*\
Description
    The linear-triangle mesh of a SteadyDomain (SteadyDomain.H) for FiniteElementSeepage.H.
    All polygon edges and sheet piles are first cut into a planar straight-line graph (crossings,
    T-junctions and overlaps resolved here, points closer than 1e-9 of the domain's size merged; the
    points where a reservoir level crosses a polygon edge added, so that no boundary edge straddles
    a level); CGAL's constrained Delaunay triangulation of it is refined by Delaunay_mesher_2 (smallest
    angle 20.7 deg where the input angles allow it, longest edge meshSize or meshSizeAt) over the
    triangles whose centroid lies in a zone and in no wall or drain.
    Boundary edges are classified by a probe just outside their midpoint: in a wall, no flow; in a
    drain, that drain; else covered by reservoirAt's reservoir, submerged; else exposed to the air.
    Along a sheet pile the nodes are split: the triangles around a node are grouped into the fans
    that meet across edges that are not on a pile, one node per fan. So a tip inside the soil (one
    fan) stays one node and the flow turns around it, a pile ending on the boundary splits its end.
\*---------------------------------------------------------------------------*/
#pragma once

#include "SteadyDomain.H"

#include <array>
#include <vector>

namespace seep {

enum class BoundaryKind {
    NoFlow,    // against a wall (or the outside of a wall-less cut-off)
    SheetPile, // either side of a thin wall: no flow
    Submerged, // under a reservoir: h = its level
    Drain,     // into a drain: seepage condition
    Exposed    // open to the air: seepage condition (a seepage face where water comes out)
};

struct SeepageBoundaryEdge
{
    std::array<int, 2> nodes; // counterclockwise along its triangle: the flow domain is on the left
    int triangle = -1;
    BoundaryKind kind = BoundaryKind::NoFlow;
    int index = -1; // the reservoir (Submerged) or drain (Drain) index into SteadyDomain, else -1
};

struct SeepageMesh
{
    std::vector<Point2> nodes;
    std::vector<std::array<int, 3>> triangles; // counterclockwise
    std::vector<int> zone;                     // per triangle: index into SteadyDomain::zones
    std::vector<SeepageBoundaryEdge> boundary;
    std::vector<int> vertex; // per node: its point of the triangulation (the copies along a pile share one)
    int vertices = 0;        // points of the triangulation; nodes - vertices = copies made along piles

    double area(int t) const;
    double minimumAngle() const; // smallest interior angle of all triangles [rad]
};

// Throws std::invalid_argument for an empty domain or a polygon with fewer than 3 vertices.
SeepageMesh buildSeepageMesh(const SteadyDomain& domain);

// Even-odd rule; a point on the boundary may fall either way.
bool pointInPolygon(const Point2& p, const std::vector<Point2>& polygon);

// Point location in a triangle mesh by a uniform grid of buckets.
class TriangleLocator
{
public:
    TriangleLocator() = default;
    TriangleLocator(const std::vector<Point2>& nodes, const std::vector<std::array<int, 3>>& triangles);
    // The triangle containing p (within a relative 1e-10 of its edges) and p's barycentric
    // coordinates in it, or -1 outside the mesh.
    int locate(const std::vector<Point2>& nodes, const std::vector<std::array<int, 3>>& triangles, const Point2& p,
               std::array<double, 3>& barycentric) const;
    // Every triangle whose bucket overlaps the box [lo, hi], each once, in increasing order.
    void candidates(const Point2& lo, const Point2& hi, std::vector<int>& out) const;

private:
    double x0_ = 0, y0_ = 0, cell_ = 1;
    int nx_ = 0, ny_ = 0;
    std::vector<int> start_, items_; // bucket c holds items_[start_[c] .. start_[c + 1])
    int cellX(double x) const;
    int cellY(double y) const;
};

} // namespace seep
