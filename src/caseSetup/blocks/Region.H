/*---------------------------------------------------------------------------*\
Description
    The space a block fills: `box (x0 y0) (x1 y1)` or `polygon ((x0 y0) (x1 y1) ... (x0 y0))`, a
    simple polygon written closed (its first vertex repeated at the end), in either orientation.
    The lattice of a region is its points (i + 1/2) dp inside it: a box's lattice starts at its
    lower corner, a polygon's at the origin, so that polygons and boxes with corners on multiples
    of dp share one lattice.

    Inside is decided so that regions sharing an edge (a slope between a shell and a core, a
    reservoir against an upstream face) partition the points on it: each such point belongs to
    exactly one of them (Region::contains), and no two blocks that touch fill the same point.

    A polygon is refused, naming the file, line and vertex, when it is not closed, has fewer than
    three distinct vertices, repeats a vertex, has no area, crosses itself, is thinner than dp
    everywhere, or has a vertex outside the `domain` box.

Usage
    dam      { type soil; polygon ((0 0) (50 0) (30 10) (20 10) (0 0)); zone dam; }
    core     { type soil; box (22 0) (28 10); zone core; }
\*---------------------------------------------------------------------------*/
#pragma once

#include "BlockGeometry.H"
#include "Dictionary.H"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace seep {

using Point2 = std::array<double, 2>;

struct Region
{
    std::string key;          // "box" or "polygon": the entry that errors about the region point at
    Box2 bounds;              // the box, or the polygon's bounding box
    std::vector<Point2> ring; // a polygon's vertices, counterclockwise, the first not repeated; empty for a box
    std::vector<int> lines;   // the line of each vertex of ring in its file
    bool reversed = false;    // the polygon was written clockwise: ring[m] is written vertex n - 1 - m
    bool isBox() const { return ring.empty(); }

    // Whether (x, y) lies inside; a point on an edge belongs to one side only (see above).
    bool contains(double x, double y) const;
    // The lattice points inside, row by row from the bottom.
    std::vector<Point2> lattice(double dp) const;
    double area() const;
    // Whether some part of the region is at least `width` thick (a disc of that diameter fits).
    bool hasPartThickerThan(double width) const;
    // The vertices of a box, counterclockwise from its lower left corner; a polygon's ring.
    std::vector<Point2> vertices() const;
};

// The region of block b: its `box` or its `polygon` (exactly one), with the checks above; a
// polygon vertex outside `domain` (when the dictionary has one) is an error.
Region readRegion(const Dictionary& b, double dp, const std::optional<Box2>& domain);

// warnIfUnresolved (BlockGeometry.H) for a region: a box by its thinnest side, a polygon when no
// part of it is as thick as the kernel support.
void warnIfUnresolved(const Dictionary& b, const std::string& name, const std::string& what, const Region& region,
                      double dp, int support);

// A polygon region from its vertices (either orientation, the first not repeated), unchecked:
// for shapes the code builds (a wall's layers along an edge).
Region polygonRegion(std::vector<Point2> ring);

// The area two regions share (Boost.Geometry's intersection).
double overlapArea(const Region& a, const Region& b);

// A point of a list as written, with its line in the file.
struct Vertex
{
    Point2 x;
    int line;
};

// `key ((x0 y0) (x1 y1) ...);` -> the points as written (a polygon's vertices, a line's points);
// usage ends the message of an entry that is not such a list.
std::vector<Vertex> readPoints(const Dictionary& b, const std::string& key, const std::string& usage);

// The block has a region entry (box or polygon).
bool hasRegion(const Dictionary& b);

// Distance from (x, y) to edge k of a polygon ring (from vertex k to vertex k + 1), and the
// position of its nearest point along the edge (0 at vertex k, 1 at vertex k + 1, unclamped).
double distanceToEdge(const std::vector<Point2>& ring, std::size_t k, double x, double y, double& along);

} // namespace seep
