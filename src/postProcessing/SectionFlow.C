#include "SectionFlow.H"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace seep {

template<>
SectionFlow<2>::SectionFlow(const FunctionObjectArgs<2>& a)
    : FunctionObject<2>(a), out_(a.seriesDir / "sectionFlow.dat")
{
    const Dictionary& d = a.dict;
    d.checkKeywords({"type", "writeInterval", "writeControl", "sections", "lines"});
    if (!d.found("sections") && !d.found("lines"))
        d.fail("sections",
               "give the sections: sections (x1 x2 ...); (vertical lines) or lines (((x0 y0) (x1 y1)) ...);");
    if (d.found("sections"))
    {
        xs_ = d.getScalarList("sections");
        if (xs_.empty()) d.fail("sections", "give at least one section: sections (x1 x2 ...);");
    }
    for (double x : xs_)
    {
        std::ostringstream what;
        what << "section x = " << x;
        a.extent.check(d, "sections", what.str(), x, 0.0, false);
    }
    if (d.found("lines"))
    {
        // ((x0 y0) (x1 y1)) pairs: the list of vectors read flat, two a line
        const std::vector<Token>& t = d.entry("lines").tokens;
        std::vector<double> numbers;
        for (const Token& tok : t)
            if (tok.type == Token::Type::number)
                numbers.push_back(std::stod(tok.text));
            else if (tok.type != Token::Type::punctuation)
                d.fail("lines", "lines takes segments by their two ends: lines (((x0 y0) (x1 y1)) ...); found '" +
                                    tok.text + "'");
        if (numbers.empty() || numbers.size() % 4 != 0)
            d.fail("lines",
                   "lines takes segments by their two ends: lines (((x0 y0) (x1 y1)) ...); " + d.foundText("lines"));
        for (std::size_t k = 0; k < numbers.size(); k += 4)
        {
            const Line l{{numbers[k], numbers[k + 1]}, {numbers[k + 2], numbers[k + 3]}};
            if (l.a == l.b) d.fail("lines", "line " + std::to_string(k / 4) + " has no length: its two ends coincide");
            for (const auto& end : {l.a, l.b})
            {
                std::ostringstream what;
                what << "line " << k / 4 << "'s end (" << end[0] << ' ' << end[1] << ')';
                a.extent.check(d, "lines", what.str(), end[0], end[1], false);
            }
            lines_.push_back(l);
        }
    }
}

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(FunctionObjectTable, sectionFlow, makeFunctionObject<SectionFlow<2>>)

template<>
double SectionFlow<2>::discharge(const System<2>& sys, double x)
{
    const auto& f = sys.fluid;
    const double h = sys.h;
    double q = 0.0;
    for (std::size_t j = 0; j < f.size(); ++j)
    {
        if (f.kind[j] != Kind::fluid) continue;
        const double r = std::abs(f.x[j][0] - x) / h;
        if (r >= 2.0) continue;
        const double t = 0.5 * r, a = 1.0 - t; // 1-D Wendland C4: (3 / 4h) (1 - t)^5 (1 + 5t + 8t^2)
        q += f.mass[j] / f.rho[j] * f.v[j][0] * 0.75 / h * a * a * a * a * a * (1.0 + 5.0 * t + 8.0 * t * t);
    }
    return q;
}

template<>
double SectionFlow<2>::discharge(const System<2>& sys, const Line& line)
{
    // q = integral of u . n ds, n ds = (dy, -dx): along a segment steeper than 45 degrees
    // q = integral over y of (u_x - u_y dx/dy) dy, the particles weighted by their horizontal
    // distance from it (as for a vertical line); along a flatter one q = integral over x of
    // (u_x dy/dx - u_y) dx, weighted by their vertical distance. The band's ends are then level
    // (or plumb): a section from a horizontal base to above a free surface loses nothing at them.
    const auto& f = sys.fluid;
    const double h = sys.h;
    const double ex = line.b[0] - line.a[0], ey = line.b[1] - line.a[1];
    const bool steep = std::abs(ey) >= std::abs(ex);
    const int s = steep ? 1 : 0, c = 1 - s; // the coordinate along which the segment is parametrised, the other
    const double slope = steep ? ex / ey : ey / ex, sign = (steep ? ey : ex) > 0.0 ? 1.0 : -1.0;
    const double lo = std::min(line.a[s], line.b[s]), hi = std::max(line.a[s], line.b[s]);
    double q = 0.0;
    for (std::size_t j = 0; j < f.size(); ++j)
    {
        if (f.kind[j] != Kind::fluid) continue;
        const double along = f.x[j][s];
        if (along < lo || along > hi) continue;
        const double r = std::abs(f.x[j][c] - (line.a[c] + (along - line.a[s]) * slope)) / h;
        if (r >= 2.0) continue;
        const double t = 0.5 * r, a = 1.0 - t; // the same weight as across a vertical line
        const double un = steep ? f.v[j][0] - f.v[j][1] * slope : f.v[j][0] * slope - f.v[j][1];
        q += f.mass[j] / f.rho[j] * un * 0.75 / h * a * a * a * a * a * (1.0 + 5.0 * t + 8.0 * t * t);
    }
    return sign * q;
}

template<>
void SectionFlow<2>::write(double time, const System<2>& sys, const RateEvaluator<2>&)
{
    std::ostringstream line;
    if (!out_.started())
    {
        line << "# discharge per unit width [m2/s] through the vertical lines x = const (in +x)";
        if (!lines_.empty()) line << " and the segments from a to b (to the right going from a to b)";
        line << "\n# Time";
        for (double x : xs_) line << " q(x=" << x << ')';
        for (const Line& l : lines_)
            line << " q(" << l.a[0] << ',' << l.a[1] << ")-(" << l.b[0] << ',' << l.b[1] << ')';
        line << '\n';
    }
    line << std::setprecision(8) << time;
    for (double x : xs_) line << ' ' << discharge(sys, x);
    for (const Line& l : lines_) line << ' ' << discharge(sys, l);
    line << '\n';
    out_.append(line.str());
}

} // namespace seep
