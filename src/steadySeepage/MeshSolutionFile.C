#include "MeshSolutionFile.H"

#include "FiniteElementSeepage.H"
#include "SteadyFileArrays.H"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace seep {

namespace {

VtkXmlArray integers(const std::string& name, std::size_t tuples, std::function<std::int64_t(std::size_t k)> value)
{
    return {"Int64", name, 1, tuples, 8, [value](std::size_t first, std::size_t count, unsigned char* out) {
                for (std::size_t k = first; k < first + count; ++k) putBytes(out, value(k));
            }};
}

} // namespace

bool exitPointOf(const FiniteElementSolution& s, Point2& exit)
{
    const std::vector<Point2>* longest = nullptr;
    double longestLength = 0.0;
    for (const auto& piece : s.freeSurface)
    {
        double length = 0.0;
        for (std::size_t k = 0; k + 1 < piece.size(); ++k)
            length += std::hypot(piece[k + 1][0] - piece[k][0], piece[k + 1][1] - piece[k][1]);
        if (length > longestLength) longestLength = length, longest = &piece;
    }
    if (!longest || s.triangles.empty()) return false;
    double area = 0.0; // the mean element size, from the mesh's area
    for (const auto& t : s.triangles)
    {
        const Point2 &a = s.nodes[std::size_t(t[0])], &b = s.nodes[std::size_t(t[1])], &c = s.nodes[std::size_t(t[2])];
        area += 0.5 * std::abs((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
    }
    const double size = std::sqrt(2.0 * area / double(s.triangles.size()));
    double best = 2.0 * size;
    bool found = false;
    for (const Point2& end : {longest->front(), longest->back()})
        for (std::size_t i = 0; i < s.nodes.size(); ++i)
        {
            if (s.condition[i] != NodeCondition::Exposed || !s.seepageActive[i]) continue;
            const double d = std::hypot(s.nodes[i][0] - end[0], s.nodes[i][1] - end[1]);
            if (d < best) best = d, exit = end, found = true;
        }
    return found;
}

void writeMeshSolutionFile(const std::filesystem::path& file, const FiniteElementSolution& s, double rho0, double g)
{
    const std::size_t n = s.nodes.size(), m = s.triangles.size();
    std::vector<double> sx, sy; // the surface's pieces, NaN between them
    for (const auto& piece : s.freeSurface)
    {
        if (!sx.empty()) sx.push_back(std::nan("")), sy.push_back(std::nan(""));
        for (const Point2& p : piece) sx.push_back(p[0]), sy.push_back(p[1]);
    }
    Point2 exit{std::nan(""), std::nan("")};
    exitPointOf(s, exit);

    VtkXmlText x;
    x.add("<?xml version=\"1.0\"?>\n"
          "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\" "
          "compressor=\"vtkZLibDataCompressor\">\n  <UnstructuredGrid>\n    <FieldData>\n");
    const std::string field(6, ' '), data(8, ' ');
    const auto tuples = [](std::size_t k) { return "NumberOfTuples=\"" + std::to_string(k) + "\""; };
    x.array(doubles("surfaceX", 1, sx.size(), [&](std::size_t k, int) { return sx[k]; }), field, tuples(sx.size()));
    x.array(doubles("surfaceY", 1, sy.size(), [&](std::size_t k, int) { return sy[k]; }), field, tuples(sy.size()));
    x.array(doubles("exitPoint", 2, 1, [&](std::size_t, int c) { return exit[std::size_t(c)]; }), field, tuples(1));
    x.add("    </FieldData>\n    <Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfCells=\"" +
          std::to_string(m) + "\">\n      <PointData Scalars=\"h\">\n");
    x.array(doubles("h", 1, n, [&](std::size_t k, int) { return s.head[k]; }), data);
    x.array(doubles("pressureHead", 1, n, [&](std::size_t k, int) { return s.pressureHead[k]; }), data);
    x.array(doubles("p", 1, n, [&](std::size_t k, int) { return rho0 * g * std::max(0.0, s.pressureHead[k]); }), data);
    x.array(doubles("streamFunction", 1, n, [&](std::size_t k, int) { return s.streamFunction[k]; }), data);
    x.array(integers("condition", n, [&](std::size_t k) { return std::int64_t(s.condition[k]); }), data);
    x.add("      </PointData>\n      <CellData Vectors=\"U\">\n");
    x.array(doubles("U", 3, m, [&](std::size_t k, int c) { return c < 2 ? s.velocity[k][std::size_t(c)] : 0.0; }),
            data);
    x.array(integers("zone", m, [&](std::size_t k) { return std::int64_t(s.zone[k]); }), data);
    x.array(doubles("saturated", 1, m, [&](std::size_t k, int) { return s.chi[k]; }), data);
    x.add("      </CellData>\n      <Points>\n");
    x.array(doubles("Points", 3, n, [&](std::size_t k, int c) { return c < 2 ? s.nodes[k][std::size_t(c)] : 0.0; }),
            data);
    x.add("      </Points>\n      <Cells>\n");
    x.array(integers("connectivity", 3 * m, [&](std::size_t k) { return std::int64_t(s.triangles[k / 3][k % 3]); }),
            data);
    x.array(integers("offsets", m, [&](std::size_t k) { return std::int64_t(3 * (k + 1)); }), data);
    VtkXmlArray types{"UInt8", "types", 1, m, 1, [](std::size_t, std::size_t count, unsigned char* out) {
                          for (std::size_t k = 0; k < count; ++k) *out++ = 5; // VTK_TRIANGLE
                      }};
    x.array(types, data);
    x.add("      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n");
    x.write(file);
}

MeshSolution readMeshSolutionFile(const std::filesystem::path& file)
{
    const VtkXmlContent c = readSteadyFile(file);
    MeshSolution s;
    const auto& points = requireArray(c, "Points", 0, file);
    const std::size_t n = points.size() / 3;
    const auto& connectivity = requireArray(c, "connectivity", 0, file);
    const std::size_t m = connectivity.size() / 3;
    for (std::size_t k = 0; k < n; ++k) s.nodes.push_back({points[3 * k], points[3 * k + 1]});
    for (std::size_t k = 0; k < m; ++k)
    {
        std::array<int, 3> t{};
        for (int j = 0; j < 3; ++j)
        {
            const double v = connectivity[3 * k + std::size_t(j)];
            if (!(v >= 0.0 && v < double(n)))
                throw std::runtime_error(file.string() + ": a triangle's node is out of range");
            t[std::size_t(j)] = int(v);
        }
        s.triangles.push_back(t);
    }
    s.head = requireArray(c, "h", n, file);
    s.pressureHead = requireArray(c, "pressureHead", n, file);
    const auto& U = requireArray(c, "U", 3 * m, file);
    for (std::size_t k = 0; k < m; ++k) s.velocity.push_back({U[3 * k], U[3 * k + 1]});
    const auto& sx = requireArray(c, "surfaceX", 0, file);
    const auto& sy = requireArray(c, "surfaceY", sx.size(), file);
    s.surface.emplace_back();
    for (std::size_t k = 0; k < sx.size(); ++k)
        if (std::isnan(sx[k]))
            s.surface.emplace_back();
        else
            s.surface.back().push_back({sx[k], sy[k]});
    const auto& exit = requireArray(c, "exitPoint", 2, file);
    s.hasExitPoint = !std::isnan(exit[0]);
    if (s.hasExitPoint) s.exitPoint = {exit[0], exit[1]};
    if (n == 0 || m == 0) throw std::runtime_error(file.string() + " holds no mesh: rerun seepPotentialFoam");
    s.index();
    return s;
}

void MeshSolution::index()
{
    lower = upper = nodes.front();
    for (const Point2& p : nodes)
        for (int d = 0; d < 2; ++d)
            lower[std::size_t(d)] = std::min(lower[std::size_t(d)], p[std::size_t(d)]),
            upper[std::size_t(d)] = std::max(upper[std::size_t(d)], p[std::size_t(d)]);
    locator_ = TriangleLocator(nodes, triangles);
}

int MeshSolution::locate(const Point2& p, std::array<double, 3>& w) const
{
    if (p[0] < lower[0] || p[0] > upper[0] || p[1] < lower[1] || p[1] > upper[1]) return -1;
    return locator_.locate(nodes, triangles, p, w);
}

bool MeshSolution::covers(const Point2& p) const
{
    std::array<double, 3> w{};
    return locate(p, w) >= 0;
}

double MeshSolution::pressureHeadAt(const Point2& p) const
{
    std::array<double, 3> w{};
    const int t = locate(p, w);
    if (t < 0) return std::numeric_limits<double>::quiet_NaN();
    const auto& tri = triangles[std::size_t(t)];
    return w[0] * pressureHead[std::size_t(tri[0])] + w[1] * pressureHead[std::size_t(tri[1])] +
           w[2] * pressureHead[std::size_t(tri[2])];
}

Point2 MeshSolution::velocityAt(const Point2& p) const
{
    std::array<double, 3> w{};
    const int t = locate(p, w);
    if (t < 0) return {0.0, 0.0};
    const auto& tri = triangles[std::size_t(t)];
    const double psi = w[0] * pressureHead[std::size_t(tri[0])] + w[1] * pressureHead[std::size_t(tri[1])] +
                       w[2] * pressureHead[std::size_t(tri[2])];
    return psi > 0.0 ? velocity[std::size_t(t)] : Point2{0.0, 0.0};
}

double MeshSolution::surfaceAt(double x) const
{
    double top = std::numeric_limits<double>::quiet_NaN();
    for (const auto& piece : surface)
        for (std::size_t k = 0; k + 1 < piece.size(); ++k)
        {
            const Point2& a = piece[k];
            const Point2& b = piece[k + 1];
            if ((x < a[0] && x < b[0]) || (x > a[0] && x > b[0])) continue;
            const double y = a[0] == b[0] ? std::max(a[1], b[1]) : a[1] + (x - a[0]) * (b[1] - a[1]) / (b[0] - a[0]);
            if (!(y <= top)) top = y;
        }
    return top;
}

} // namespace seep
