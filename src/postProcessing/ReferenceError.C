#include "ReferenceError.H"

#include "FreeSurface.H"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace seep {

template<>
ReferenceError<2>::ReferenceError(const FunctionObjectArgs<2>& a)
    : FunctionObject<2>(a), out_(a.seriesDir / "referenceError.dat")
{
    const Dictionary& d = a.dict;
    const System<2>& sys = a.sys;
    const std::filesystem::path& caseDir = a.caseDir;
    d.checkKeywords({"type", "writeInterval", "writeControl", "columns", "threshold"});
    const int columns = d.getOrDefault<int>("columns", 100);
    if (columns < 1) d.fail("columns", "columns must be at least 1");
    threshold_ = d.getOrDefault<double>("threshold", 0.5);
    if (!(threshold_ > 0.0 && threshold_ < 1.0)) d.fail("threshold", "threshold must lie between 0 and 1");
    const auto dir = caseDir / "postProcessing/seepPotentialFoam";
    if (std::filesystem::exists(dir / "head.vtu"))
    {
        try
        {
            mesh_ = readMeshSolutionFile(dir / "head.vtu");
        }
        catch (const std::runtime_error& e)
        {
            d.fail("type", e.what());
        }
        // columns over the soil where the reference's free surface lies
        base_ = mesh_->lower[1];
        const double x0 = mesh_->lower[0], L = mesh_->upper[0] - x0;
        for (int c = 0; c < columns; ++c)
        {
            const double x = x0 + (c + 0.5) * L / columns;
            if (std::isfinite(mesh_->surfaceAt(x))) xs_.push_back(x);
        }
        if (xs_.empty()) d.fail("type", (dir / "head.vtu").string() + " has no free surface to compare with");
        return;
    }
    try
    {
        reference_ = readSteadySolutionFile(dir / "head.vti");
    }
    catch (const std::runtime_error& e)
    {
        d.fail("type", e.what()); // names the file and says to run seepPotentialFoam first
    }
    const SteadySolution& s = reference_.solution;
    const double L = s.nx * s.hx;
    for (int c = 0; c < columns; ++c) xs_.push_back(reference_.x0 + (c + 0.5) * L / columns);
    xs_.push_back(reference_.x0 + L - 0.5 * sys.dp); // the face column, last
}

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(FunctionObjectTable, referenceError, makeFunctionObject<ReferenceError<2>>)

template<>
ReferenceDistance ReferenceError<2>::distance(const System<2>& sys, const RateEvaluator<2>& kernel) const
{
    if (mesh_)
    {
        const MeshSolution& m = *mesh_;
        const auto ys = FreeSurface<2>::surfaceHeights(sys, kernel, xs_, base_, sys.domainMax[1], threshold_);
        ReferenceDistance r;
        for (std::size_t c = 0; c < xs_.size(); ++c)
        {
            const double e = (std::isfinite(ys[c]) ? ys[c] : base_) - m.surfaceAt(xs_[c]);
            r.surfaceRMS += e * e;
            r.surfaceMean += e;
            r.surfaceMax = std::max(r.surfaceMax, std::abs(e));
        }
        r.surfaceRMS = std::sqrt(r.surfaceRMS / double(xs_.size()));
        r.surfaceMean /= double(xs_.size());
        r.faceError = std::nan("");
        const auto& f = sys.fluid;
        const double rhoG = sys.constants.eos.rho0 * sys.gravity();
        double sum = 0.0;
        long count = 0;
        for (std::size_t i = 0; i < f.size(); ++i)
        {
            if (f.kind[i] != Kind::fluid) continue;
            const double psi = m.pressureHeadAt({f.x[i][0], f.x[i][1]});
            if (!(psi > 0.0)) continue;
            const double e = f.p[i] / rhoG - psi;
            sum += e * e;
            ++count;
        }
        r.headRMS = count ? std::sqrt(sum / double(count)) : std::nan("");
        return r;
    }
    const SteadySolution& s = reference_.solution;
    const double x0 = reference_.x0, y0 = reference_.y0, L = s.nx * s.hx;
    const auto ys = FreeSurface<2>::surfaceHeights(sys, kernel, xs_, y0, sys.domainMax[1], threshold_);
    ReferenceDistance r;
    const std::size_t n = xs_.size() - 1;
    auto error = [&](std::size_t c) {
        const double y = std::isfinite(ys[c]) ? ys[c] : y0;
        return (y - y0) - s.surfaceAt(xs_[c] - x0);
    };
    for (std::size_t c = 0; c < n; ++c)
    {
        const double e = error(c);
        r.surfaceRMS += e * e;
        r.surfaceMean += e;
        r.surfaceMax = std::max(r.surfaceMax, std::abs(e));
    }
    r.surfaceRMS = std::sqrt(r.surfaceRMS / double(n));
    r.surfaceMean /= double(n);
    r.faceError = error(n);

    const auto& f = sys.fluid;
    const double rhoG = sys.constants.eos.rho0 * sys.gravity();
    double sum = 0.0;
    long count = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        if (f.kind[i] != Kind::fluid) continue;
        const double x = f.x[i][0] - x0, y = f.x[i][1] - y0;
        if (x < 0.0 || x > L || y < 0.0 || y > s.surfaceAt(x)) continue;
        const double e = f.p[i] / rhoG - s.pressureHeadAt(x, y);
        sum += e * e;
        ++count;
    }
    r.headRMS = count ? std::sqrt(sum / double(count)) : std::nan("");
    return r;
}

template<>
void ReferenceError<2>::write(double time, const System<2>& sys, const RateEvaluator<2>& kernel)
{
    const ReferenceDistance r = distance(sys, kernel);
    std::ostringstream line;
    if (!out_.started() && mesh_)
        line << "# distance from seepPotentialFoam's steady solution (finite elements, " << mesh_->triangles.size()
             << " triangles), in m\n"
             << "# Time surfaceRMS surfaceMax surfaceMean faceError headRMS\n";
    else if (!out_.started())
    {
        const SteadySolution& s = reference_.solution;
        line << "# distance from seepPotentialFoam's steady solution (" << s.nx << " x " << s.ny
             << " cells, exit point " << s.exitHeight << " m), in m\n"
             << "# Time surfaceRMS surfaceMax surfaceMean faceError headRMS\n";
    }
    line << std::setprecision(6) << time << ' ' << r.surfaceRMS << ' ' << r.surfaceMax << ' ' << r.surfaceMean << ' '
         << r.faceError << ' ' << r.headRMS << '\n';
    out_.append(line.str());
}

} // namespace seep
