/*---------------------------------------------------------------------------*\
Description
    The memory and time of writing the particles as a .vtp, with seepSph's streamed writer
    (src/io/VtkWriter.H: columns read from the particle arrays through functions of the point
    index, compressed through a 1 MB buffer) against VTK's own vtkXMLPolyDataWriter fed the same
    arrays (zlib, appended, as ours). VTK's polydata holds one array per field over all points:
    the water and wall particles are two sets in seepSph, and positions and velocities have two
    components where VTK's points and vectors have three, so each array is a copy; its vertex
    cells (so that ParaView shows the points) are two more Int64 arrays.

    Prints the extra resident memory the write needed (peak during the write less the resident
    memory before it, by resetting VmHWM through /proc/self/clear_refs), per particle, and the
    time. One writer a process, so that each starts from the same memory.

Usage
    build/bin/vtkWriterMemory ours 1000000 /tmp/ours.vtp
    build/bin/vtkWriterMemory vtk 1000000 /tmp/vtk.vtp
\*---------------------------------------------------------------------------*/
#include "DamBreakSystem.H"
#include "VtkWriter.H"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

using namespace seep;

namespace {

long statusKiB(const std::string& key) // VmRSS or VmHWM of this process, KiB
{
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind(key + ":", 0) == 0) return std::stol(line.substr(key.size() + 1));
    return -1;
}

void resetPeak() { std::ofstream("/proc/self/clear_refs") << "5"; }

// Row r of the water (r < nf) or of the walls.
struct Rows
{
    const System<2>& sys;
    std::size_t nf() const { return sys.fluid.size(); }
    std::size_t size() const { return sys.fluid.size() + sys.wall.size(); }
    Vec<2> x(std::size_t r) const { return r < nf() ? sys.fluid.x[r] : sys.wall.x[r - nf()]; }
    Vec<2> v(std::size_t r) const { return r < nf() ? sys.fluid.v[r] : sys.wall.v[r - nf()]; }
    double p(std::size_t r) const { return r < nf() ? sys.fluid.p[r] : sys.wall.p[r - nf()]; }
    double rho(std::size_t r) const { return r < nf() ? sys.fluid.rho[r] : sys.wall.rho[r - nf()]; }
    long type(std::size_t r) const { return r < nf() ? long(sys.fluid.kind[r]) : long(Kind::wall); }
    long id(std::size_t r) const { return r < nf() ? sys.fluid.id[r] : sys.wall.id[r - nf()]; }
};

void writeOurs(const Rows& rows, const std::string& file)
{
    VtkPointData d;
    d.size = rows.size();
    d.points = [&](std::size_t r) { return Vector3{rows.x(r)[0], rows.x(r)[1], 0.0}; };
    d.scalars = {{"p", [&](std::size_t r) { return rows.p(r); }}, {"rho", [&](std::size_t r) { return rows.rho(r); }}};
    d.vectors = {{"U", [&](std::size_t r) { return Vector3{rows.v(r)[0], rows.v(r)[1], 0.0}; }}};
    d.labels = {{"type", [&](std::size_t r) { return rows.type(r); }},
                {"id", [&](std::size_t r) { return rows.id(r); }}};
    writeVtp(file, d);
}

void writeVtk(const Rows& rows, const std::string& file)
{
    const vtkIdType n = vtkIdType(rows.size());
    vtkNew<vtkPolyData> poly;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    vtkNew<vtkDoubleArray> U, p, rho;
    vtkNew<vtkTypeInt64Array> type, id;
    U->SetName("U");
    U->SetNumberOfComponents(3);
    U->SetNumberOfTuples(n);
    for (auto* a : {p.Get(), rho.Get()}) a->SetNumberOfTuples(n);
    p->SetName("p");
    rho->SetName("rho");
    for (auto* a : {type.Get(), id.Get()}) a->SetNumberOfTuples(n);
    type->SetName("type");
    id->SetName("id");
    for (vtkIdType r = 0; r < n; ++r)
    {
        const auto i = std::size_t(r);
        points->SetPoint(r, rows.x(i)[0], rows.x(i)[1], 0.0);
        U->SetTuple3(r, rows.v(i)[0], rows.v(i)[1], 0.0);
        p->SetValue(r, rows.p(i));
        rho->SetValue(r, rows.rho(i));
        type->SetValue(r, rows.type(i));
        id->SetValue(r, rows.id(i));
    }
    vtkNew<vtkTypeInt64Array> offsets, connectivity;
    offsets->SetNumberOfTuples(n + 1);
    connectivity->SetNumberOfTuples(n);
    for (vtkIdType r = 0; r <= n; ++r) offsets->SetValue(r, r);
    for (vtkIdType r = 0; r < n; ++r) connectivity->SetValue(r, r);
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);
    poly->SetPoints(points);
    poly->SetVerts(verts);
    for (vtkDataArray* a : {static_cast<vtkDataArray*>(U.Get()), static_cast<vtkDataArray*>(p.Get()),
                            static_cast<vtkDataArray*>(rho.Get()), static_cast<vtkDataArray*>(type.Get()),
                            static_cast<vtkDataArray*>(id.Get())})
        poly->GetPointData()->AddArray(a);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(file.c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    writer->SetCompressionLevel(1);
    writer->SetHeaderTypeToUInt64();
    writer->Write();
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 4 || (std::string(argv[1]) != "ours" && std::string(argv[1]) != "vtk"))
    {
        std::cerr << "usage: vtkWriterMemory ours|vtk WATER_PARTICLES FILE.vtp\n";
        return 1;
    }
    const bench::DamBreak d = bench::damBreakSystem(std::stol(argv[2]));
    const Rows rows{d.sys};
    const long before = statusKiB("VmRSS");
    resetPeak();
    const auto t0 = std::chrono::steady_clock::now();
    if (std::string(argv[1]) == "ours")
        writeOurs(rows, argv[3]);
    else
        writeVtk(rows, argv[3]);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const long peak = statusKiB("VmHWM");
    std::printf("%s: %zu particles, resident before %.1f MB, peak during the write %.1f MB: %.1f bytes a particle "
                "more, %.2f s\n",
                argv[1], rows.size(), before / 1024.0, peak / 1024.0, (peak - before) * 1024.0 / double(rows.size()),
                seconds);
    return 0;
}
