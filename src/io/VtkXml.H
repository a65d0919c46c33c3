/*---------------------------------------------------------------------------*\
Description
    VTK's XML file format (VTK 9: header_type UInt64, appended raw data compressed in 32 KiB zlib
    blocks, what vtkXMLWriter writes in that mode), written and read here without the VTK library:
    the writer streams each array from a function, so no copy of the data is made, and seepSph's
    applications need no VTK at run time (tests read the files back with VTK's own readers).
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace seep {

// One DataArray of the appended section: its type ("Float64", "Int64", "UInt8"), name, components, tuples,
// and fill(first, count, out) that puts the bytes of tuples [first, first + count) into out.
struct VtkXmlArray
{
    std::string type, name;
    int components = 1;
    std::size_t tuples = 0;
    std::size_t bytesPerTuple = 8;
    std::function<void(std::size_t first, std::size_t count, unsigned char* out)> fill;
};

// The XML part of a file, written as text, with arrays placed where they belong.
class VtkXmlText
{
public:
    // `opening`: from <?xml to the dataset element's first child (the caller's; VTKFile must
    // carry header_type="UInt64" compressor="vtkZLibDataCompressor").
    void add(const std::string& text) { xml_ += text; }
    // A <DataArray .../> with a placeholder offset; `attributes` are extra ones (NumberOfTuples).
    void array(VtkXmlArray a, const std::string& indent, const std::string& attributes = "");
    // The text, then <AppendedData> with every array in order, then </VTKFile>; atomically.
    void write(const std::filesystem::path& file) const;

private:
    std::string xml_;
    std::vector<std::pair<VtkXmlArray, std::size_t>> arrays_; // array, placeholder's place in xml_
};

// A file in that form: its XML part and its arrays by name (values as double, tuple by tuple;
// Int64 ones exact below 2^53).
// std::runtime_error naming the file for anything else (base64 or uncompressed data, other
// header types, damaged blocks).
struct VtkXmlContent
{
    std::string xml;
    std::map<std::string, std::vector<double>> arrays;
    std::map<std::string, int> components;
    // The value of attribute `name` of the first element `element` (empty if none).
    std::string attribute(const std::string& element, const std::string& name) const;
};

VtkXmlContent readVtkXml(const std::filesystem::path& file);

std::string xmlEscape(const std::string& s);
std::string exactNumber(double v); // the shortest text that reads back as the same double

// Appends the bytes of v at out and moves out past them (for VtkXmlArray::fill).
template<class T>
void putBytes(unsigned char*& out, T v)
{
    static_assert(std::is_trivially_copyable_v<T>);
    std::memcpy(out, &v, sizeof(T));
    out += sizeof(T);
}

} // namespace seep
