#include "TimeDirectories.H"

#include <algorithm>
#include <charconv>

namespace seep {

std::vector<TimeDirectory> listTimeDirectories(const std::filesystem::path& caseDir)
{
    std::vector<TimeDirectory> out;
    if (!std::filesystem::is_directory(caseDir)) return out;
    for (const auto& e : std::filesystem::directory_iterator(caseDir))
    {
        if (!e.is_directory()) continue;
        const std::string name = e.path().filename().string();
        double t = 0.0;
        const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), t);
        if (ec == std::errc() && end == name.data() + name.size() && t >= 0.0) out.push_back({t, name});
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
    return out;
}

} // namespace seep
