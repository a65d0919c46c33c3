#include "Sets.H"

#include "FieldFile.H"
#include "Interpolation.H"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace seep {

template<>
Sets<2>::Sets(const FunctionObjectArgs<2>& a)
    : FunctionObject<2>(a), dir_(a.dir), timePrecision_(a.timePrecision), force_(a.seriesDir / "force")
{
    const Dictionary& d = a.dict;
    d.checkKeywords({"type", "fields", "axis", "sets", "writeInterval", "writeControl"});
    for (const Token& t : d.entry("fields").tokens)
    {
        if (t.type == Token::Type::punctuation) continue;
        if (t.text == "p" || t.text == "h")
            scalars_.push_back(t.text);
        else if (t.text == "U")
            writeU_ = true;
        else
            throw InputError(t.where.file, t.where.line,
                             "keyword 'fields': sets can sample p, U and h, not '" + t.text + "'");
    }
    axis_ = d.getWordOrDefault("axis", {"distance", "x", "y", "xyz"}, "distance");
    // `sets { name { ... } ... }` (OpenFOAM's current form) or `sets ( name { ... } ... );`
    std::vector<std::pair<std::string, Dictionary>> sets;
    if (d.isDict("sets"))
    {
        for (const Entry& e : d.subDict("sets").entries())
        {
            if (!e.isDict())
                d.subDict("sets").fail(e.keyword,
                                       "each set is a sub-dictionary: " + e.keyword + " { type uniform; ... }");
            sets.emplace_back(e.keyword, *e.dict);
        }
    }
    else
        sets = d.getDictList("sets");
    for (const auto& [name, s] : sets)
    {
        s.checkKeywords({"type", "start", "end", "nPoints"});
        const std::string type = s.get<std::string>("type");
        if (type != "uniform" && type != "lineUniform")
            s.fail("type",
                   "a set is `type uniform;` (or lineUniform): nPoints evenly from start to end, not '" + type + "'");
        const auto p0 = s.getNumbers("start", 3), p1 = s.getNumbers("end", 3);
        const int n = s.get<int>("nPoints");
        if (n < 2) s.fail("nPoints", "a set needs nPoints >= 2");
        Line l{name, Vec<2>(p0[0], p0[1]), Vec<2>(p1[0], p1[1]), {}};
        if ((l.end - l.start).norm() == 0.0) s.fail("end", "the set's end is its start: it has no length");
        for (int i = 0; i < n; ++i) l.points.push_back(l.start + (double(i) / (n - 1)) * (l.end - l.start));
        for (const Vec<2>& x : {l.start, l.end})
        {
            std::ostringstream what;
            what << "set " << name << "'s end (" << x[0] << ' ' << x[1] << " 0)";
            a.extent.check(s, x == l.start ? "start" : "end", what.str(), x[0], x[1], true);
        }
        lines_.push_back(std::move(l));
    }
    if (lines_.empty())
        d.fail("sets", "give at least one set: sets { base { type uniform; start (..); end (..); nPoints N; } }");
    if (scalars_.empty() && !writeU_) d.fail("fields", "give the fields to sample: fields (p h U);");
}

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(FunctionObjectTable, sets, makeFunctionObject<Sets<2>>)

template<>
void Sets<2>::write(double time, const System<2>& sys, const RateEvaluator<2>& kernel)
{
    const auto dir = dir_ / timeName(time, timePrecision_);
    std::filesystem::create_directories(dir);
    const double rho0g = sys.constants.eos.rho0 * sys.gravity();
    std::ostringstream force;
    if (!force_.started())
    {
        force << "# force of the pressure on each set per unit width [N/m], integral of p ds\n# Time";
        for (const Line& l : lines_) force << ' ' << l.name;
        force << '\n';
    }
    force << std::setprecision(8) << time;
    for (const Line& l : lines_)
    {
        std::ostringstream scalars, U;
        scalars << std::setprecision(8);
        U << std::setprecision(8);
        double integral = 0.0, lastP = 0.0;
        const double ds = (l.end - l.start).norm() / double(l.points.size() - 1);
        for (std::size_t i = 0; i < l.points.size(); ++i)
        {
            const Vec<2>& x = l.points[i];
            const PointSample<2> s = samplePoint(sys, kernel, x);
            std::ostringstream coordinate;
            coordinate << std::setprecision(8);
            if (axis_ == "distance")
                coordinate << (x - l.start).norm();
            else if (axis_ == "x")
                coordinate << x[0];
            else if (axis_ == "y")
                coordinate << x[1];
            else
                coordinate << x[0] << ' ' << x[1] << " 0";
            scalars << coordinate.str();
            for (const std::string& f : scalars_)
                scalars << ' ' << (f == "p" ? s.p : s.wet() ? x[1] + s.p / rho0g : std::nan(""));
            scalars << '\n';
            U << coordinate.str() << ' ' << s.U[0] << ' ' << s.U[1] << " 0\n";
            if (i > 0) integral += 0.5 * (lastP + s.p) * ds;
            lastP = s.p;
        }
        if (!scalars_.empty())
        {
            std::string file = l.name;
            for (const std::string& f : scalars_) file += "_" + f;
            writeFileAtomically(dir / (file + ".xy"), scalars.str());
        }
        if (writeU_) writeFileAtomically(dir / (l.name + "_U.xy"), U.str());
        force << ' ' << integral;
    }
    force << '\n';
    if (std::find(scalars_.begin(), scalars_.end(), "p") != scalars_.end()) force_.append(force.str());
}

} // namespace seep
