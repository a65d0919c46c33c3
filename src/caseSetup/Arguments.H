/*---------------------------------------------------------------------------*\
Description
    The command line shared by every seepSph application, OpenFOAM style: -case DIR, -help.
\*---------------------------------------------------------------------------*/
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace seep {

struct Arguments
{
    std::filesystem::path caseDir = ".";
    bool dryRun = false; // -dryRun, for the applications that offer it
};

// Parses argv; prints the usage and returns nullopt for -help; throws std::invalid_argument
// with a ready message on a bad command line.
std::optional<Arguments> parseArguments(int argc, char** argv, const std::string& application,
                                        const std::string& purpose, bool offersDryRun = false);

// OpenFOAM-style banner: application, case, host, date.
void printBanner(const std::string& application, const Arguments& args);

// The main() of every application: parses the command line, prints the banner, runs `body` and
// turns an exception into one FATAL ERROR message on stderr (then `afterError`, e.g. "Nothing was
// written.") and exit status 1. Returns body's status, 0 after -help.
int runApplicationMain(int argc, char** argv, const std::string& application, const std::string& purpose,
                       const std::function<int(const Arguments&)>& body, const std::string& afterError = "",
                       bool offersDryRun = false);

} // namespace seep
