#include "SteadySolutionFile.H"

#include "SteadyFileArrays.H"

#include <sstream>
#include <stdexcept>
#include <string>

namespace seep {

void writeSteadySolutionFile(const std::filesystem::path& file, const SteadySolution& s, double x0, double y0,
                             double rho0, double g)
{
    const std::size_t n = std::size_t(s.nx + 1) * std::size_t(s.ny + 1), m = s.surfaceX.size();
    const std::string extent = "0 " + std::to_string(s.nx) + " 0 " + std::to_string(s.ny) + " 0 0";
    VtkXmlText x;
    x.add("<?xml version=\"1.0\"?>\n"
          "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\" "
          "compressor=\"vtkZLibDataCompressor\">\n"
          "  <ImageData WholeExtent=\"" +
          extent + "\" Origin=\"" + exactNumber(x0) + " " + exactNumber(y0) + " 0\" Spacing=\"" + exactNumber(s.hx) +
          " " + exactNumber(s.hy) + " 1\" Direction=\"1 0 0 0 1 0 0 0 1\">\n    <FieldData>\n");
    const std::string field(6, ' '), point(8, ' ');
    x.array(doubles("surfaceX", 1, m, [&](std::size_t k, int) { return s.surfaceX[k]; }), field,
            "NumberOfTuples=\"" + std::to_string(m) + "\"");
    x.array(doubles("surfaceY", 1, m, [&](std::size_t k, int) { return s.surfaceY[k]; }), field,
            "NumberOfTuples=\"" + std::to_string(m) + "\"");
    x.array(doubles("exitHeight", 1, 1, [&](std::size_t, int) { return s.exitHeight; }), field, "NumberOfTuples=\"1\"");
    x.add("    </FieldData>\n    <Piece Extent=\"" + extent + "\">\n      <PointData>\n");
    // node k = j (nx + 1) + i: x fastest, as VTK orders image points
    const auto yOf = [&](std::size_t k) { return s.y(int(k / std::size_t(s.nx + 1))); };
    x.array(doubles("h", 1, n, [&](std::size_t k, int) { return s.pressureHead[k] + yOf(k) + y0; }), point);
    x.array(doubles("psi", 1, n, [&](std::size_t k, int) { return s.pressureHead[k]; }), point);
    x.array(doubles("p", 1, n, [&](std::size_t k, int) { return rho0 * g * s.pressureHead[k]; }), point);
    x.array(doubles("U", 3, n, [&](std::size_t k, int c) { return c == 0 ? s.qx[k] : c == 1 ? s.qy[k] : 0.0; }), point);
    x.add("      </PointData>\n      <CellData>\n      </CellData>\n    </Piece>\n  </ImageData>\n");
    x.write(file);
}

SteadySolutionFile readSteadySolutionFile(const std::filesystem::path& file)
{
    const VtkXmlContent c = readSteadyFile(file);
    int extent[6] = {0, 0, 0, 0, 0, 0};
    double origin[3] = {0, 0, 0}, spacing[3] = {0, 0, 0};
    std::istringstream e(c.attribute("ImageData", "WholeExtent")), o(c.attribute("ImageData", "Origin")),
        h(c.attribute("ImageData", "Spacing"));
    for (int& v : extent) e >> v;
    for (double& v : origin) o >> v;
    for (double& v : spacing) h >> v;
    if (!e || !o || !h || extent[0] != 0 || extent[2] != 0 || extent[1] < 1 || extent[3] < 1)
        throw std::runtime_error(file.string() + " cannot be read as the grid of a steady solution (damaged, or not "
                                                 "written by seepPotentialFoam): rerun seepPotentialFoam");
    SteadySolutionFile f;
    f.x0 = origin[0];
    f.y0 = origin[1];
    SteadySolution& s = f.solution;
    s.method = "read from " + file.string();
    s.nx = extent[1];
    s.ny = extent[3];
    s.hx = spacing[0];
    s.hy = spacing[1];
    const std::size_t n = std::size_t(s.nx + 1) * std::size_t(s.ny + 1);
    s.pressureHead = requireArray(c, "psi", n, file);
    const std::vector<double>& U = requireArray(c, "U", 3 * n, file);
    s.qx.resize(n);
    s.qy.resize(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        s.qx[k] = U[3 * k];
        s.qy[k] = U[3 * k + 1];
    }
    s.surfaceX = requireArray(c, "surfaceX", 0, file);
    s.surfaceY = requireArray(c, "surfaceY", s.surfaceX.size(), file);
    s.exitHeight = requireArray(c, "exitHeight", 1, file)[0];
    return f;
}

} // namespace seep
