/*---------------------------------------------------------------------------*\
Description
    What the steady solution files (SteadySolutionFile.H: head.vti, MeshSolutionFile.H: head.vtu)
    share: a Float64 array written from a function of (tuple, component), the file read back (it
    must exist and be whole), and an array of it that must be there with the right size.
\*---------------------------------------------------------------------------*/
#pragma once

#include "VtkXml.H"

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace seep {

inline VtkXmlArray doubles(const std::string& name, int components, std::size_t tuples,
                           std::function<double(std::size_t k, int c)> value)
{
    return {"Float64",
            name,
            components,
            tuples,
            8 * std::size_t(components),
            [value, components](std::size_t first, std::size_t count, unsigned char* out) {
                for (std::size_t k = first; k < first + count; ++k)
                    for (int c = 0; c < components; ++c) putBytes(out, value(k, c));
            }};
}

// The file's content; std::runtime_error naming it, and saying to run seepPotentialFoam, when it
// is missing or cannot be read.
inline VtkXmlContent readSteadyFile(const std::filesystem::path& file)
{
    if (!std::filesystem::exists(file))
        throw std::runtime_error(file.string() + " does not exist: run seepPotentialFoam first");
    try
    {
        return readVtkXml(file);
    }
    catch (const std::runtime_error& e)
    {
        throw std::runtime_error(std::string(e.what()) + ": rerun seepPotentialFoam");
    }
}

// The array `name` of `values` values (any number when 0); std::runtime_error naming the file.
inline const std::vector<double>& requireArray(const VtkXmlContent& c, const char* name, std::size_t values,
                                               const std::filesystem::path& file)
{
    const auto it = c.arrays.find(name);
    if (it == c.arrays.end() || (values > 0 && it->second.size() != values))
        throw std::runtime_error(file.string() + ": no array '" + name +
                                 "' of the right size; rerun seepPotentialFoam to write it again");
    return it->second;
}

} // namespace seep
