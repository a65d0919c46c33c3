#include "Arguments.H"

#include "Dictionary.H"

#include <boost/program_options.hpp>

#include <chrono>
#include <ctime>
#include <iostream>
#include <stdexcept>
#include <unistd.h>

namespace seep {

namespace po = boost::program_options;

std::optional<Arguments> parseArguments(int argc, char** argv, const std::string& application,
                                        const std::string& purpose, bool offersDryRun)
{
    Arguments a;
    std::string caseDir = ".";
    po::options_description options("Options");
    options.add_options()("case", po::value<std::string>(&caseDir)->value_name("dir"),
                          "case directory (default: the current directory)")("help", "print this usage and exit");
    if (offersDryRun) options.add_options()("dryRun", "check the case and estimate the run; write nothing");
    po::variables_map vm;
    try
    {
        // -case and --case alike, as OpenFOAM users type them
        const int style = po::command_line_style::unix_style | po::command_line_style::allow_long_disguise;
        po::store(po::command_line_parser(argc, argv).options(options).style(style).run(), vm);
        po::notify(vm);
    }
    catch (const po::error& e)
    {
        throw std::invalid_argument(application + ": " + e.what() + "\nTry '" + application + " -help'.");
    }
    if (vm.count("help"))
    {
        std::cout << "Usage: " << application << " [OPTIONS]\n\n" << purpose << "\n\n";
        for (const auto& o : options.options())
            std::cout << "  -" << o->long_name() << (o->long_name() == "case" ? " <dir>" : "") << "\n      "
                      << o->description() << '\n';
        std::cout << '\n';
        return std::nullopt;
    }
    a.caseDir = caseDir;
    a.dryRun = vm.count("dryRun") > 0;
    if (!std::filesystem::is_directory(a.caseDir))
        throw std::invalid_argument(application + ": case directory '" + caseDir + "' does not exist");
    return a;
}

void printBanner(const std::string& application, const Arguments& args)
{
    char host[256] = "unknown";
    gethostname(host, sizeof host - 1);
    const std::time_t now = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%b %d %Y %H:%M:%S", std::localtime(&now));
    std::cout << "/*---------------------------------------------------------------------------*\\\n"
              << "  seepSph: free-surface seepage with SPH\n"
              << "\\*---------------------------------------------------------------------------*/\n"
              << "Build  : seepSph 0.1\n"
              << "Exec   : " << application << '\n'
              << "Date   : " << date << '\n'
              << "Host   : " << host << '\n'
              << "Case   : " << std::filesystem::absolute(args.caseDir).lexically_normal().string() << '\n'
              << '\n';
}

int runApplicationMain(int argc, char** argv, const std::string& application, const std::string& purpose,
                       const std::function<int(const Arguments&)>& body, const std::string& afterError,
                       bool offersDryRun)
{
    const std::string tail = afterError.empty() ? "\n" : "\n" + afterError + "\n";
    try
    {
        const auto args = parseArguments(argc, argv, application, purpose, offersDryRun);
        if (!args) return 0;
        printBanner(application, *args);
        return body(*args);
    }
    catch (const InputError& e)
    {
        std::cerr << "\n--> seepSph FATAL ERROR in input:\n    " << e.what() << "\n" << tail;
        return 1;
    }
    catch (const std::exception& e)
    {
        std::cerr << "\n--> seepSph FATAL ERROR:\n    " << e.what() << "\n" << tail;
        return 1;
    }
}

} // namespace seep
