// ParaView output with VTK's XML writer (.vtp) and a hand-written .pvd collection index
// (VTK 9 has no writer for .pvd files; ParaView's reader for them is vtkPVDReader).
#include "VtkWriter.H"

#include "Dictionary.H" // seep::InputError

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkLongLongArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace seep {

namespace {

static_assert(sizeof(Vector3) == 3 * sizeof(double), "Vector3 must be three packed doubles");

void checkArray(std::set<std::string>& names, const std::string& name, std::size_t size,
                std::size_t nPoints, const void* values)
{
    if (name.empty()) throw std::invalid_argument("writeVtp: point-data array without a name");
    if (!values) throw std::invalid_argument("writeVtp: array '" + name + "' is null");
    if (!names.insert(name).second) {
        throw std::invalid_argument("writeVtp: two point-data arrays named '" + name + "'");
    }
    if (size != nPoints) {
        throw std::invalid_argument("writeVtp: array '" + name + "' has " + std::to_string(size) +
                                    " values for " + std::to_string(nPoints) + " points");
    }
}

vtkSmartPointer<vtkDoubleArray> doubleArray(const std::string& name, const double* values,
                                            vtkIdType nTuples, int nComponents)
{
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name.c_str());
    a->SetNumberOfComponents(nComponents);
    a->SetNumberOfTuples(nTuples);
    if (nTuples > 0) {
        std::memcpy(a->GetPointer(0), values,
                    static_cast<std::size_t>(nTuples) * nComponents * sizeof(double));
    }
    return a;
}

std::string xmlEscape(const std::string& s)
{
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string xmlUnescape(const std::string& s)
{
    static const std::pair<const char*, char> entities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (std::size_t i = 0; i < s.size();) {
        bool replaced = false;
        if (s[i] == '&') {
            for (const auto& [text, c] : entities) {
                const std::size_t len = std::strlen(text);
                if (s.compare(i, len, text) == 0) {
                    out += c;
                    i += len;
                    replaced = true;
                    break;
                }
            }
        }
        if (!replaced) out += s[i++];
    }
    return out;
}

// Shortest text that reads back as the same double.
std::string exactNumber(double v)
{
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof(buf), v);
    return std::string(buf, res.ptr);
}

// Index n of a file named <base>_<n>.vtp, or -1.
long fileIndex(const std::string& fileName, const std::string& base)
{
    const std::string prefix = base + "_";
    const std::string suffix = ".vtp";
    if (fileName.size() <= prefix.size() + suffix.size() ||
        fileName.compare(0, prefix.size(), prefix) != 0 ||
        fileName.compare(fileName.size() - suffix.size(), suffix.size(), suffix) != 0) {
        return -1;
    }
    const char* first = fileName.data() + prefix.size();
    const char* last = fileName.data() + fileName.size() - suffix.size();
    long n = -1;
    const auto res = std::from_chars(first, last, n);
    if (res.ec != std::errc() || res.ptr != last || n < 0) return -1;
    return n;
}

// The (timestep, file) pairs of the <DataSet .../> elements of a .pvd file.
std::vector<std::pair<double, std::string>> readPvd(const std::filesystem::path& pvd)
{
    std::ifstream in(pvd, std::ios::binary);
    if (!in) throw InputError(pvd.string(), 0, "cannot open the ParaView collection");
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();

    std::vector<std::pair<double, std::string>> entries;
    const std::string tag = "<DataSet";
    for (std::size_t pos = text.find(tag); pos != std::string::npos;
         pos = text.find(tag, pos + tag.size())) {
        const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
        const std::size_t close = text.find('>', pos);
        if (close == std::string::npos)
            throw InputError(pvd.string(), line, "unterminated <DataSet");
        const std::string element = text.substr(pos + tag.size(), close - pos - tag.size());

        auto attribute = [&](const std::string& name) -> std::string {
            // name="value" or name='value', preceded by white space
            for (std::size_t at = element.find(name); at != std::string::npos;
                 at = element.find(name, at + 1)) {
                if (at == 0 || !std::isspace(static_cast<unsigned char>(element[at - 1]))) continue;
                std::size_t i = at + name.size();
                while (i < element.size() && std::isspace(static_cast<unsigned char>(element[i])))
                    ++i;
                if (i >= element.size() || element[i] != '=') continue;
                ++i;
                while (i < element.size() && std::isspace(static_cast<unsigned char>(element[i])))
                    ++i;
                if (i >= element.size() || (element[i] != '"' && element[i] != '\'')) break;
                const char quote = element[i];
                const std::size_t end = element.find(quote, i + 1);
                if (end == std::string::npos) break;
                return xmlUnescape(element.substr(i + 1, end - i - 1));
            }
            throw InputError(pvd.string(), line, "<DataSet> without a " + name + " attribute");
        };

        const std::string t = attribute("timestep");
        const std::string file = attribute("file");
        double time = 0.0;
        const char* first = t.data();
        const char* last = t.data() + t.size();
        if (first != last && *first == '+') ++first;
        const auto res = std::from_chars(first, last, time);
        if (res.ec != std::errc() || res.ptr != last) {
            throw InputError(pvd.string(), line, "bad timestep \"" + t + "\"");
        }
        entries.emplace_back(time, file);
    }
    return entries;
}

} // namespace

void writeVtp(const std::filesystem::path& file, const VtkPointData& data)
{
    const std::size_t n = data.points.size();
    const auto nIds = static_cast<vtkIdType>(n);

    std::set<std::string> names;
    for (const auto& [name, values] : data.scalars)
        checkArray(names, name, values ? values->size() : 0, n, values);
    for (const auto& [name, values] : data.vectors)
        checkArray(names, name, values ? values->size() : 0, n, values);
    for (const auto& [name, values] : data.labels)
        checkArray(names, name, values ? values->size() : 0, n, values);

    vtkNew<vtkPolyData> poly;

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetData(doubleArray("Points", n ? data.points[0].data() : nullptr, nIds, 3));
    poly->SetPoints(points);

    // One vertex cell per point: offsets 0..n, connectivity 0..n-1.
    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    offsets->SetNumberOfValues(nIds + 1);
    connectivity->SetNumberOfValues(nIds);
    for (vtkIdType i = 0; i < nIds; ++i) {
        offsets->SetValue(i, i);
        connectivity->SetValue(i, i);
    }
    offsets->SetValue(nIds, nIds);
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);
    poly->SetVerts(verts);

    vtkPointData* pd = poly->GetPointData();
    for (const auto& [name, values] : data.scalars) {
        pd->AddArray(doubleArray(name, values->data(), nIds, 1));
    }
    for (const auto& [name, values] : data.vectors) {
        pd->AddArray(doubleArray(name, n ? (*values)[0].data() : nullptr, nIds, 3));
    }
    for (const auto& [name, values] : data.labels) {
        // Always Int64, so that an array keeps its type over a whole time series.
        vtkNew<vtkLongLongArray> a;
        a->SetName(name.c_str());
        a->SetNumberOfValues(nIds);
        for (vtkIdType i = 0; i < nIds; ++i) a->SetValue(i, (*values)[static_cast<std::size_t>(i)]);
        pd->AddArray(a);
    }

    const std::filesystem::path tmp = temporaryPathFor(file);

    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff(); // raw binary, not base64
    writer->SetHeaderTypeToUInt64(); // arrays over 4 GiB
    writer->SetCompressorTypeToZLib();
    const int ok = writer->Write();
    if (ok != 1 || writer->GetErrorCode() != 0) {
        std::remove(tmp.c_str());
        throw std::runtime_error("cannot write " + file.string() +
                                 " (vtkXMLPolyDataWriter failed)");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec) {
        std::remove(tmp.c_str());
        throw std::runtime_error("cannot rename " + tmp.string() + " to " + file.string() + ": " +
                                 ec.message());
    }
}

VtkSeries::VtkSeries(std::filesystem::path directory, std::string baseName, double keepUpTo)
    : dir_(std::move(directory)), base_(std::move(baseName)), pvd_(dir_ / (base_ + ".pvd"))
{
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) {
        throw std::runtime_error("cannot create directory " + dir_.string() + ": " + ec.message());
    }
    if (keepUpTo < 0.0 || !std::filesystem::exists(pvd_)) return;

    const double limit = keepUpTo + 1e-12 * std::abs(keepUpTo);
    const auto old = readPvd(pvd_);
    for (const auto& entry : old) {
        if (entry.first <= limit) {
            entries_.push_back(entry);
            next_ = std::max(next_, fileIndex(entry.second, base_) + 1);
        }
    }
    // Drop the later entries from the file now, not only at the next add().
    if (entries_.size() != old.size()) writePvd();
}

void VtkSeries::add(double time, const VtkPointData& data)
{
    char index[32];
    std::snprintf(index, sizeof(index), "%06ld", next_);
    const std::string name = base_ + "_" + index + ".vtp";
    writeVtp(dir_ / name, data);
    ++next_;

    // Keep the series increasing in time: an entry at the same or a later time is replaced
    // (e.g. the start time written again after a restart).
    const double limit = time - 1e-12 * std::abs(time);
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                  [limit](const auto& e) { return e.first >= limit; }),
                   entries_.end());
    entries_.emplace_back(time, name);
    writePvd();
}

void VtkSeries::writePvd() const
{
    std::string text = "<?xml version=\"1.0\"?>\n"
                       "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                       "  <Collection>\n";
    for (const auto& [time, file] : entries_) {
        text += "    <DataSet timestep=\"" + exactNumber(time) +
                "\" group=\"\" part=\"0\" file=\"" + xmlEscape(file) + "\"/>\n";
    }
    text += "  </Collection>\n</VTKFile>\n";
    writeFileAtomically(pvd_, text);
}

} // namespace seep
