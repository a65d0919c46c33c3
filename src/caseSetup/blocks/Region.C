#include "Region.H"

#include <boost/geometry.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace seep {

namespace bg = boost::geometry;

namespace {

using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, false, true>; // counterclockwise, closed
using BSegment = bg::model::segment<BPoint>;

std::string shown(const Point2& p)
{
    std::ostringstream s;
    s << '(' << p[0] << ' ' << p[1] << ')';
    return s.str();
}

BPolygon toBoost(const std::vector<Point2>& ring)
{
    BPolygon poly;
    for (const Point2& p : ring) bg::append(poly.outer(), BPoint(p[0], p[1]));
    bg::append(poly.outer(), BPoint(ring.front()[0], ring.front()[1]));
    return poly;
}

// Twice the signed area (positive counterclockwise).
double twiceSignedArea(const std::vector<Point2>& ring)
{
    double a = 0.0;
    for (std::size_t k = 0; k < ring.size(); ++k)
    {
        const Point2& p = ring[k];
        const Point2& q = ring[(k + 1) % ring.size()];
        a += p[0] * q[1] - q[0] * p[1];
    }
    return a;
}

} // namespace

// `key ((x0 y0) (x1 y1) ...);` -> the points as written, each with its line.
std::vector<Vertex> readPoints(const Dictionary& b, const std::string& key, const std::string& usage)
{
    const std::vector<Token>& t = b.entry(key).tokens;
    if (t.size() < 2 || t.front().text != "(" || t.back().text != ")") b.fail(key, usage);
    std::vector<Vertex> v;
    for (std::size_t i = 1; i + 1 < t.size(); i += 4)
    {
        if (t[i].text != "(" || i + 3 >= t.size() - 1 || t[i + 3].text != ")" || t[i + 1].type != Token::Type::number ||
            t[i + 2].type != Token::Type::number)
            throw InputError(t[i].where.file, t[i].where.line,
                             "keyword '" + key + "': vertex " + std::to_string(v.size()) + " is not a pair (x y); " +
                                 usage);
        try
        {
            v.push_back({{std::stod(t[i + 1].text), std::stod(t[i + 2].text)}, t[i].where.line});
        }
        catch (const std::out_of_range&) // 1e400
        {
            throw InputError(t[i].where.file, t[i].where.line,
                             "keyword '" + key + "': vertex " + std::to_string(v.size()) +
                                 " is out of range for a double");
        }
    }
    return v;
}

namespace {

// `polygon ((x0 y0) (x1 y1) ...);` -> the vertices as written, each with its line.
std::vector<Vertex> readVertices(const Dictionary& b)
{
    return readPoints(b, "polygon",
                      "polygon takes its vertices in order, the first repeated at the end: "
                      "polygon ((x0 y0) (x1 y1) (x2 y2) (x0 y0)); " +
                          b.foundText("polygon"));
}

// The checks of a polygon as written (closed, simple, with area), then counterclockwise without
// the repeated vertex.
Region readPolygon(const Dictionary& b, double dp, const std::optional<Box2>& domain)
{
    const std::string file = b.entry("polygon").where.file;
    std::vector<Vertex> v = readVertices(b);
    const auto failAt = [&](const Vertex& at, const std::string& message) {
        throw InputError(file, at.line, "keyword 'polygon': " + message);
    };
    if (v.size() >= 3 && v.back().x != v.front().x)
        failAt(v.back(), "the polygon is not closed: its last vertex " + shown(v.back().x) + " is not its first " +
                             shown(v.front().x) + "; repeat the first vertex at the end");
    if (v.size() < 4)
        b.fail("polygon", "a polygon needs at least three vertices and its first repeated at the end (" +
                              std::to_string(v.size()) + " given); " + b.foundText("polygon"));
    v.pop_back();
    const std::size_t n = v.size();
    for (std::size_t k = 0; k < n; ++k)
        if (v[k].x == v[(k + 1) % n].x)
        {
            const std::size_t later = (k + 1) % n == 0 ? k : k + 1;
            failAt(v[later], "vertex " + std::to_string(later) + ' ' + shown(v[later].x) +
                                 " repeats its neighbour: the edge between them has no length");
        }
    if (n < 3) b.fail("polygon", "a polygon needs at least three distinct vertices; " + b.foundText("polygon"));
    if (domain)
        for (std::size_t k = 0; k < n; ++k)
        {
            const Point2& p = v[k].x;
            const double tol = 1e-9 * std::max(1.0, std::abs(p[0]) + std::abs(p[1]));
            if (p[0] < domain->lower[0] - tol || p[0] > domain->upper[0] + tol || p[1] < domain->lower[1] - tol ||
                p[1] > domain->upper[1] + tol)
                failAt(v[k], "vertex " + std::to_string(k) + ' ' + shown(p) + " lies outside the domain " +
                                 shown(domain->lower) + ' ' + shown(domain->upper) +
                                 " of system/blockParticlesDict: water there would be removed");
        }

    std::vector<Point2> ring;
    for (const Vertex& w : v) ring.push_back(w.x);
    // degenerate: every vertex on the line through the first two
    double extent = 0.0;
    for (const Point2& p : ring) extent = std::max({extent, std::abs(p[0] - ring[0][0]), std::abs(p[1] - ring[0][1])});
    bool collinear = true;
    for (const Point2& p : ring)
        collinear = collinear && std::abs((ring[1][0] - ring[0][0]) * (p[1] - ring[0][1]) -
                                          (ring[1][1] - ring[0][1]) * (p[0] - ring[0][0])) <= 1e-12 * extent * extent;
    if (collinear) failAt(v[0], "the polygon is degenerate: its vertices lie on one line and it encloses no area");

    // simple: neighbouring edges meet at their shared vertex only (the second does not turn
    // straight back along the first), other edges not at all
    for (std::size_t k = 0; k < n; ++k)
    {
        const Point2& a = ring[(k + n - 1) % n];
        const Point2& c = ring[k];
        const Point2& d = ring[(k + 1) % n];
        const double cross = (c[0] - a[0]) * (d[1] - c[1]) - (c[1] - a[1]) * (d[0] - c[0]);
        const double dot = (c[0] - a[0]) * (d[0] - c[0]) + (c[1] - a[1]) * (d[1] - c[1]);
        if (cross == 0.0 && dot < 0.0)
            failAt(v[k], "the polygon crosses itself: at vertex " + std::to_string(k) + ' ' + shown(c) +
                             " its boundary turns straight back along the edge before it");
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        const BSegment si(BPoint(ring[i][0], ring[i][1]), BPoint(ring[(i + 1) % n][0], ring[(i + 1) % n][1]));
        for (std::size_t j = i + 2; j < n; ++j)
        {
            if (i == 0 && j == n - 1) continue; // neighbours
            const BSegment sj(BPoint(ring[j][0], ring[j][1]), BPoint(ring[(j + 1) % n][0], ring[(j + 1) % n][1]));
            if (!bg::intersects(si, sj)) continue;
            std::vector<BPoint> at;
            bg::intersection(si, sj, at);
            std::ostringstream m;
            m << "the polygon crosses itself: edge " << i << " from " << shown(ring[i]) << " to "
              << shown(ring[(i + 1) % n]) << " meets edge " << j << " from " << shown(ring[j]) << " to "
              << shown(ring[(j + 1) % n]);
            if (!at.empty()) m << " at (" << at.front().x() << ' ' << at.front().y() << ')';
            m << "; list the vertices in order around the boundary";
            failAt(v[j], m.str());
        }
    }

    Region r = polygonRegion(ring);
    r.lines.clear();
    for (const Vertex& w : v) r.lines.push_back(w.line);
    if (r.reversed) std::reverse(r.lines.begin(), r.lines.end());
    if (!r.hasPartThickerThan(dp))
        b.fail("polygon", "the polygon is thinner than dp (" + std::to_string(dp) +
                              ") everywhere: no part of it holds a particle's cell; widen it or refine dp");
    return r;
}

} // namespace

void warnIfUnresolved(const Dictionary& b, const std::string& name, const std::string& what, const Region& region,
                      double dp, int support)
{
    if (region.isBox())
    {
        warnIfUnresolved(b, name, what, thinnest(region.bounds), dp, support);
        return;
    }
    if (region.hasPartThickerThan(support * dp)) return;
    std::ostringstream m;
    m << "block '" << name << "': no part of " << what << " is as thick as the " << support
      << " dp of the kernel support (2h, " << support * dp << " m): dp = " << dp << " m does not resolve it";
    b.warn("polygon", m.str());
}

Region polygonRegion(std::vector<Point2> ring)
{
    Region r;
    r.key = "polygon";
    if (twiceSignedArea(ring) < 0.0)
    {
        std::reverse(ring.begin(), ring.end());
        r.reversed = true;
    }
    r.lines.assign(ring.size(), 0);
    r.bounds.lower = r.bounds.upper = ring[0];
    for (const Point2& p : ring)
        for (int d = 0; d < 2; ++d)
        {
            r.bounds.lower[d] = std::min(r.bounds.lower[d], p[d]);
            r.bounds.upper[d] = std::max(r.bounds.upper[d], p[d]);
        }
    r.ring = std::move(ring);
    return r;
}

// GCC 12 sees a Boost.Geometry rescaling factor as maybe uninitialized (it is set on every path)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
double overlapArea(const Region& a, const Region& b)
{
    bg::model::multi_polygon<BPolygon> shared;
    bg::intersection(toBoost(a.vertices()), toBoost(b.vertices()), shared);
    return bg::area(shared);
}
#pragma GCC diagnostic pop

bool hasRegion(const Dictionary& b) { return b.found("box") || b.found("polygon"); }

Region readRegion(const Dictionary& b, double dp, const std::optional<Box2>& domain)
{
    if (b.found("box") && b.found("polygon")) b.fail("polygon", "a block takes either a box or a polygon, not both");
    if (b.found("polygon")) return readPolygon(b, dp, domain);
    if (!b.found("box")) b.fail("box", "the block needs its space: box (x0 y0) (x1 y1); or polygon ((x0 y0) ...);");
    Region r;
    r.key = "box";
    r.bounds = readBox(b);
    return r;
}

bool Region::contains(double x, double y) const
{
    if (isBox()) return x >= bounds.lower[0] && x < bounds.upper[0] && y >= bounds.lower[1] && y < bounds.upper[1];
    // Crossings of the ray to the right of (x, y), each edge counted when (x, y) lies on or left of
    // it, upward. The test is computed from the edge's lower and upper ends whichever way the
    // polygon runs, so that two polygons sharing an edge compute the same number and a point on
    // it belongs to exactly one of them (the one on its right going up); a point on a horizontal
    // edge belongs to the region above. (Boost.Geometry's within and covered_by give a boundary
    // point to neither and to both.)
    bool inside = false;
    const std::size_t n = ring.size();
    for (std::size_t k = 0; k < n; ++k)
    {
        const Point2& a = ring[k];
        const Point2& b = ring[(k + 1) % n];
        if ((a[1] <= y) == (b[1] <= y)) continue;
        const Point2& lo = a[1] < b[1] ? a : b;
        const Point2& hi = a[1] < b[1] ? b : a;
        const double s = (hi[0] - lo[0]) * (y - lo[1]) - (hi[1] - lo[1]) * (x - lo[0]);
        if (s >= 0.0) inside = !inside;
    }
    return inside;
}

std::vector<Point2> Region::lattice(double dp) const
{
    std::vector<Point2> points;
    if (isBox())
    {
        for (double y : seep::lattice(bounds.lower[1], bounds.upper[1], dp))
            for (double x : seep::lattice(bounds.lower[0], bounds.upper[0], dp)) points.push_back({x, y});
        return points;
    }
    const auto first = [&](double lo) { return long(std::ceil(lo / dp - 0.5)); };
    const auto last = [&](double hi) { return long(std::floor(hi / dp - 0.5)); };
    for (long j = first(bounds.lower[1]); j <= last(bounds.upper[1]); ++j)
        for (long i = first(bounds.lower[0]); i <= last(bounds.upper[0]); ++i)
        {
            const double x = (double(i) + 0.5) * dp, y = (double(j) + 0.5) * dp;
            if (contains(x, y)) points.push_back({x, y});
        }
    return points;
}

double Region::area() const
{
    if (isBox()) return (bounds.upper[0] - bounds.lower[0]) * (bounds.upper[1] - bounds.lower[1]);
    return 0.5 * twiceSignedArea(ring);
}

bool Region::hasPartThickerThan(double width) const
{
    if (isBox()) return thinnest(bounds) >= width * (1.0 - 1e-9);
    // the polygon shrunk by width/2 keeps some area
    bg::model::multi_polygon<BPolygon> shrunk;
    bg::buffer(toBoost(ring), shrunk, bg::strategy::buffer::distance_symmetric<double>(-0.5 * width * (1.0 - 1e-9)),
               bg::strategy::buffer::side_straight(), bg::strategy::buffer::join_miter(),
               bg::strategy::buffer::end_flat(), bg::strategy::buffer::point_square());
    return bg::area(shrunk) > 0.0;
}

std::vector<Point2> Region::vertices() const
{
    if (!isBox()) return ring;
    return {bounds.lower, {bounds.upper[0], bounds.lower[1]}, bounds.upper, {bounds.lower[0], bounds.upper[1]}};
}

double distanceToEdge(const std::vector<Point2>& ring, std::size_t k, double x, double y, double& along)
{
    const Point2& a = ring[k];
    const Point2& b = ring[(k + 1) % ring.size()];
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    along = ((x - a[0]) * ex + (y - a[1]) * ey) / (ex * ex + ey * ey);
    const double t = std::clamp(along, 0.0, 1.0);
    return std::hypot(x - a[0] - t * ex, y - a[1] - t * ey);
}

} // namespace seep
