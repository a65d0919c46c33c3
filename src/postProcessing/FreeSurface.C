#include "FreeSurface.H"

#include "FieldFile.H"
#include "Interpolation.H"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace seep {

namespace {

struct ColumnProblem
{
    const System<2>* sys;
    const RateEvaluator<2>* kernel;
    double x, threshold;
};

double shepardMinusThreshold(double y, void* params)
{
    const auto* c = static_cast<const ColumnProblem*>(params);
    return fluidShepard(*c->sys, *c->kernel, Vec<2>(c->x, y)) - c->threshold;
}

// Brent's method on [lo, hi] where the Shepard sum crosses the threshold.
double refine(ColumnProblem& problem, double lo, double hi, double tolerance)
{
    gsl_function F{&shepardMinusThreshold, &problem};
    gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(s, &F, lo, hi);
    double root = 0.5 * (lo + hi);
    for (int iter = 0; iter < 60; ++iter)
    {
        gsl_root_fsolver_iterate(s);
        root = gsl_root_fsolver_root(s);
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), tolerance, 0.0) ==
            GSL_SUCCESS)
            break;
    }
    gsl_root_fsolver_free(s);
    return root;
}

} // namespace

template<>
FreeSurface<2>::FreeSurface(const FunctionObjectArgs<2>& a)
    : FunctionObject<2>(a), dir_(a.dir), timePrecision_(a.timePrecision)
{
    const Dictionary& d = a.dict;
    const System<2>& sys = a.sys;
    d.checkKeywords({"type", "writeInterval", "writeControl", "xRange", "spacing", "threshold"});
    double x0 = sys.domainMin[0], x1 = sys.domainMax[0];
    if (d.found("xRange"))
    {
        const auto r = d.getNumbers("xRange", 2);
        x0 = r[0];
        x1 = r[1];
        if (!(x1 > x0)) d.fail("xRange", "xRange (xmin xmax) needs xmax > xmin");
        const SampleExtent& e = a.extent;
        std::ostringstream what;
        what << "xRange (" << r[0] << ' ' << r[1] << ")";
        if (!(std::max(r[0], e.x0) < std::min(r[1], e.x1)))
            e.check(d, "xRange", what.str(), r[0] < e.x0 ? r[0] : r[1], 0.0, false);
    }
    const double spacing = d.getOrDefault<double>("spacing", sys.dp);
    if (!(spacing > 0.0)) d.fail("spacing", "spacing must be positive");
    threshold_ = d.getOrDefault<double>("threshold", 0.5);
    if (!(threshold_ > 0.0 && threshold_ < 1.0)) d.fail("threshold", "threshold must lie between 0 and 1");
    for (double x = x0 + 0.5 * spacing; x < x1; x += spacing) xs_.push_back(x);
    yMin_ = sys.domainMin[1];
    yMax_ = sys.domainMax[1];
}

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(FunctionObjectTable, freeSurface, makeFunctionObject<FreeSurface<2>>)

template<>
std::vector<double> FreeSurface<2>::surfaceHeights(const System<2>& sys, const RateEvaluator<2>& kernel,
                                                   const std::vector<double>& xs, double yMin, double yMax,
                                                   double threshold)
{
    std::vector<double> ys(xs.size(), std::numeric_limits<double>::quiet_NaN());
    const double step = 0.25 * sys.dp;
    gsl_set_error_handler_off();
#pragma omp parallel for schedule(dynamic)
    for (long c = 0; c < long(xs.size()); ++c)
    {
        ColumnProblem problem{&sys, &kernel, xs[c], threshold};
        double above = yMax;
        double fAbove = shepardMinusThreshold(above, &problem);
        for (double y = yMax - step; y >= yMin; y -= step)
        {
            const double f = shepardMinusThreshold(y, &problem);
            if (f >= 0.0 && fAbove < 0.0)
            {
                ys[c] = refine(problem, y, above, 1e-4 * sys.dp);
                break;
            }
            above = y;
            fAbove = f;
        }
    }
    return ys;
}

template<>
void FreeSurface<2>::write(double time, const System<2>& sys, const RateEvaluator<2>& kernel)
{
    const auto ys = surfaceHeights(sys, kernel, xs_, yMin_, yMax_, threshold_);
    std::ostringstream o;
    o << "#  x  y\n" << std::setprecision(8);
    for (std::size_t c = 0; c < xs_.size(); ++c)
        if (std::isfinite(ys[c])) o << xs_[c] << ' ' << ys[c] << '\n';
    const auto dir = dir_ / timeName(time, timePrecision_);
    std::filesystem::create_directories(dir);
    writeFileAtomically(dir / "freeSurface.xy", o.str());
}

} // namespace seep
