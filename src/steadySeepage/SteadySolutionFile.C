#include "SteadySolutionFile.H"

#include "FieldFile.H"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>

#include <stdexcept>
#include <string>

namespace seep {

namespace {

vtkDoubleArray* addArray(vtkFieldData* data, const char* name, int components, long tuples)
{
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(components);
    a->SetNumberOfTuples(tuples);
    data->AddArray(a);
    return a.GetPointer();
}

vtkDataArray* requireArray(vtkFieldData* data, const char* name, long tuples, const std::filesystem::path& file)
{
    vtkDataArray* a = data ? data->GetArray(name) : nullptr;
    if (!a || (tuples >= 0 && a->GetNumberOfTuples() != tuples))
        throw std::runtime_error(file.string() + ": no array '" + name +
                                 "' of the right size; rerun seepPotentialFoam to write it again");
    return a;
}

} // namespace

void writeSteadySolutionFile(const std::filesystem::path& file, const SteadySolution& s, double x0, double y0,
                             double rho0, double g)
{
    vtkNew<vtkImageData> image;
    image->SetDimensions(s.nx + 1, s.ny + 1, 1);
    image->SetOrigin(x0, y0, 0.0);
    image->SetSpacing(s.hx, s.hy, 1.0);
    const long n = long(s.nx + 1) * (s.ny + 1);
    vtkPointData* points = image->GetPointData();
    vtkDoubleArray* h = addArray(points, "h", 1, n);
    vtkDoubleArray* psi = addArray(points, "psi", 1, n);
    vtkDoubleArray* p = addArray(points, "p", 1, n);
    vtkDoubleArray* U = addArray(points, "U", 3, n);
    for (int j = 0; j <= s.ny; ++j)
        for (int i = 0; i <= s.nx; ++i)
        {
            const long k = s.node(i, j);
            h->SetValue(k, s.pressureHead[k] + s.y(j) + y0);
            psi->SetValue(k, s.pressureHead[k]);
            p->SetValue(k, rho0 * g * s.pressureHead[k]);
            U->SetTuple3(k, s.qx[k], s.qy[k], 0.0);
        }
    vtkFieldData* field = image->GetFieldData();
    const long m = long(s.surfaceX.size());
    vtkDoubleArray* sx = addArray(field, "surfaceX", 1, m);
    vtkDoubleArray* sy = addArray(field, "surfaceY", 1, m);
    for (long k = 0; k < m; ++k)
    {
        sx->SetValue(k, s.surfaceX[k]);
        sy->SetValue(k, s.surfaceY[k]);
    }
    addArray(field, "exitHeight", 1, 1)->SetValue(0, s.exitHeight);

    const auto tmp = temporaryPathFor(file);
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(image);
    writer->SetDataModeToAppended();
    if (writer->Write() != 1)
    {
        std::filesystem::remove(tmp);
        throw std::runtime_error("cannot write " + file.string());
    }
    std::filesystem::rename(tmp, file);
}

SteadySolutionFile readSteadySolutionFile(const std::filesystem::path& file)
{
    if (!std::filesystem::exists(file))
        throw std::runtime_error(file.string() + " does not exist: run seepPotentialFoam first");
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(file.c_str());
    // VTK's own messages about a damaged file would bury the one below
    const int warnings = vtkObject::GetGlobalWarningDisplay();
    vtkObject::GlobalWarningDisplayOff();
    reader->Update();
    vtkObject::SetGlobalWarningDisplay(warnings);
    vtkImageData* image = reader->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    if (dims[0] < 2 || dims[1] < 2)
        throw std::runtime_error(file.string() + " cannot be read as the grid of a steady solution (damaged, or not "
                                                 "written by seepPotentialFoam): rerun seepPotentialFoam");
    double origin[3], spacing[3];
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    SteadySolutionFile f;
    f.x0 = origin[0];
    f.y0 = origin[1];
    SteadySolution& s = f.solution;
    s.method = "read from " + file.string();
    s.nx = dims[0] - 1;
    s.ny = dims[1] - 1;
    s.hx = spacing[0];
    s.hy = spacing[1];
    const long n = long(dims[0]) * dims[1];
    vtkDataArray* psi = requireArray(image->GetPointData(), "psi", n, file);
    vtkDataArray* U = requireArray(image->GetPointData(), "U", n, file);
    s.pressureHead.resize(n);
    s.qx.resize(n);
    s.qy.resize(n);
    for (long k = 0; k < n; ++k)
    {
        s.pressureHead[k] = psi->GetComponent(k, 0);
        s.qx[k] = U->GetComponent(k, 0);
        s.qy[k] = U->GetComponent(k, 1);
    }
    vtkDataArray* sx = requireArray(image->GetFieldData(), "surfaceX", -1, file);
    vtkDataArray* sy = requireArray(image->GetFieldData(), "surfaceY", sx->GetNumberOfTuples(), file);
    for (long k = 0; k < sx->GetNumberOfTuples(); ++k)
    {
        s.surfaceX.push_back(sx->GetComponent(k, 0));
        s.surfaceY.push_back(sy->GetComponent(k, 0));
    }
    s.exitHeight = requireArray(image->GetFieldData(), "exitHeight", 1, file)->GetComponent(0, 0);
    return f;
}

} // namespace seep
