#include "Probes.H"

#include <iomanip>
#include <sstream>

namespace seep {

namespace {

// OpenFOAM's probes layout: columns left-aligned, width precision + 7 (shared/notes/model.md 6)
constexpr int precision = 6;
constexpr int width = precision + 7;

void header(std::ofstream& out, const std::vector<Vec<2>>& points)
{
    for (std::size_t i = 0; i < points.size(); ++i)
        out << "# Probe " << i << " (" << points[i][0] << ' ' << points[i][1] << " 0)\n";
    out << std::left << std::setw(width) << "# Time";
    for (std::size_t i = 0; i < points.size(); ++i) out << std::setw(width) << i;
    out << '\n';
}

} // namespace

template<>
Probes<2>::Probes(const std::string& name, const Dictionary& d, const std::filesystem::path& dir,
                  double interval, double startTime)
    : FunctionObject<2>(name, interval, startTime)
{
    d.checkKeywords({"type", "fields", "probeLocations", "writeInterval", "writeControl"});
    for (const Token& t : d.entry("fields").tokens)
    {
        if (t.type == Token::Type::punctuation) continue;
        if (t.text == "p")
            writeP_ = true;
        else if (t.text == "U")
            writeU_ = true;
        else
            throw InputError(t.where.file, t.where.line,
                             "keyword 'fields': probes can sample p and U, not '" + t.text + "'");
    }
    for (const auto& v : d.getVectorList("probeLocations", 3)) points_.push_back(Vec<2>(v[0], v[1]));
    if (points_.empty()) d.fail("probeLocations", "give at least one probe location");
    dir_ = dir;
}

template<>
void Probes<2>::write(double time, const System<2>& sys, const RateEvaluator<2>& kernel)
{
    if (!p_.is_open() && !U_.is_open()) // opened at the first write: a bad input writes nothing
    {
        std::filesystem::create_directories(dir_);
        if (writeP_)
        {
            p_.open(dir_ / "p");
            header(p_, points_);
        }
        if (writeU_)
        {
            U_.open(dir_ / "U");
            header(U_, points_);
        }
    }
    if (writeP_) p_ << std::left << std::setprecision(precision) << std::setw(width) << time;
    if (writeU_) U_ << std::left << std::setprecision(precision) << std::setw(width) << time;
    for (const Vec<2>& x : points_)
    {
        const PointSample<2> s = samplePoint(sys, kernel, x);
        if (writeP_) p_ << std::setw(width) << s.p;
        if (writeU_)
        {
            std::ostringstream u;
            u << std::setprecision(precision) << '(' << s.U[0] << ' ' << s.U[1] << " 0)";
            U_ << std::setw(width) << u.str() << ' ';
        }
    }
    if (writeP_) p_ << std::endl;
    if (writeU_) U_ << std::endl;
}

} // namespace seep
