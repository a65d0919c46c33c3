/*---------------------------------------------------------------------------*\
Description
    The time directories of a case: names that read as numbers (OpenFOAM's habit), sorted.
\*---------------------------------------------------------------------------*/
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace seep {

struct TimeDirectory
{
    double time;
    std::string name;
};

std::vector<TimeDirectory> listTimeDirectories(const std::filesystem::path& caseDir);

} // namespace seep
