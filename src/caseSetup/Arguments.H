// The command line shared by every seepSph application, OpenFOAM style: -case DIR, -help.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace seep {

struct Arguments
{
    std::filesystem::path caseDir = ".";
};

// Parses argv; prints the usage and returns nullopt for -help; throws std::invalid_argument
// with a ready message on a bad command line.
std::optional<Arguments> parseArguments(int argc, char** argv, const std::string& application,
                                        const std::string& purpose);

// OpenFOAM-style banner: application, case, host, date.
void printBanner(const std::string& application, const Arguments& args);

} // namespace seep
