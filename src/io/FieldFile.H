/*---------------------------------------------------------------------------*\
Description
    Particle fields in OpenFOAM's ASCII field-file layout, one file per field inside a time
    directory, e.g. `0.5/U`:

      FoamFile { version 2.0; format ascii; class vectorField; location "0.5"; object U; }
      <N>
      (
      (x y z)
      ...
      )

    Vectors are always written with three components (z = 0 in 2-D) as OpenFOAM users expect.
\*---------------------------------------------------------------------------*/
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace seep {

using Vector3 = std::array<double, 3>;

// `precision` significant digits (controlDict writePrecision). Each file is written to a temporary
// name in the same directory and renamed into place, so a reader never sees half a file.
void writeScalarField(const std::filesystem::path& file, const std::string& location, const std::vector<double>& values,
                      int precision);
void writeVectorField(const std::filesystem::path& file, const std::string& location,
                      const std::vector<Vector3>& values, int precision);
void writeLabelField(const std::filesystem::path& file, const std::string& location, const std::vector<long>& values);

// The same files from `n` values given by value(i), i = 0..n-1, formatted through a small
// buffer: no copy of the field is made (the solver writes straight from its particle arrays).
void writeScalarField(const std::filesystem::path& file, const std::string& location, std::size_t n,
                      const std::function<double(std::size_t)>& value, int precision);
void writeVectorField(const std::filesystem::path& file, const std::string& location, std::size_t n,
                      const std::function<Vector3(std::size_t)>& value, int precision);
void writeLabelField(const std::filesystem::path& file, const std::string& location, std::size_t n,
                     const std::function<long(std::size_t)>& value);

// Readers check the FoamFile class against the expected one and the count against the list
// length; errors are seep::InputError naming the file and line.
std::vector<double> readScalarField(const std::filesystem::path& file);
std::vector<Vector3> readVectorField(const std::filesystem::path& file);
std::vector<long> readLabelField(const std::filesystem::path& file);

// Readers accept any white space and // and /* */ comments, the one-line form `3(1 2 3)` and
// OpenFOAM's uniform-list form `3{1.5}`. Writers throw std::runtime_error on I/O errors.

// Write `text` to `file` atomically (AtomicFile.H). Missing parent directories are created.
void writeFileAtomically(const std::filesystem::path& file, const std::string& text);

// OpenFOAM-style name of a time directory: shortest representation with up to `precision`
// significant digits ("0", "0.5", "12.25", "1e-05"), i.e. printf's %.{precision}g.
// Precisions are clamped to 1..17 here and in the writers.
std::string timeName(double time, int precision = 12);

} // namespace seep
