#include "SolverCase.H"

#include <limits>

#include "AtomicFile.H"
#include "SystemBuilder.H"
#include "TimeDirectories.H"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

namespace seep {

namespace fs = std::filesystem;

namespace {

// The time directory with particles that controlDict's startFrom names, if there is one.
std::optional<std::string> findStartDirectory(const fs::path& caseDir, const RunControls& c)
{
    std::vector<TimeDirectory> times;
    for (const auto& t : listTimeDirectories(caseDir))
        if (fs::exists(caseDir / t.name / "positions")) times.push_back(t);
    if (c.startFrom == StartFrom::latestTime)
        return times.empty() ? std::nullopt : std::optional<std::string>(times.back().name);
    for (const auto& t : times)
        if (std::abs(t.time - c.startTime) <= 1e-12 * std::max(1.0, c.startTime)) return t.name;
    return std::nullopt;
}

std::string startDirectory(const fs::path& caseDir, const RunControls& c)
{
    if (const auto name = findStartDirectory(caseDir, c)) return *name;
    if (c.startFrom == StartFrom::latestTime)
        throw InputError((caseDir / "system/controlDict").string(), 0,
                         "startFrom latestTime: no time directory with particles; run blockParticles first");
    throw InputError((caseDir / "system/controlDict").string(), 0,
                     "startTime " + timeName(c.startTime) + ": no time directory '" + timeName(c.startTime) +
                         "' with particles; run blockParticles first");
}

// What ParaView shows of the particles: the columns of a time directory less mass and zone, and
// the water's total head h = y + p/(rho0 g) (NaN on wall and soil particles: they hold no water).
VtkPointData vtkPointDataOf(const ParticleColumns& c, const CaseSettings& settings)
{
    VtkPointData d;
    d.size = c.size;
    d.points = c.position;
    const double rho0g = settings.constants.eos.rho0 * settings.g.norm();
    const auto head = [c, rho0g](std::size_t i) {
        const long t = c.type(i);
        if (t == long(Kind::wall) || t == long(Kind::soil)) return std::numeric_limits<double>::quiet_NaN();
        return c.position(i)[1] + c.p(i) / rho0g;
    };
    d.scalars = {{"p", c.p}, {"h", head}, {"rho", c.rho}, {"porosity", c.porosity}};
    d.vectors = {{"U", c.U}};
    d.labels = {{"type", c.type}, {"id", c.id}};
    return d;
}

} // namespace

SolverCase::SolverCase(const fs::path& dir, Start from) : caseDir(dir)
{
    controls = readRunControls(Dictionary::readFile(caseDir / "system/controlDict"));
    settings = readCaseSettings(caseDir);
    const Dictionary blocksDict = Dictionary::readFile(caseDir / "system/blockParticlesDict");
    blocks = readParticleBlocks(blocksDict, settings);

    if (from == Start::blocksIfNoTimeDirectory && !findStartDirectory(caseDir, controls))
    {
        startName = "system/blockParticlesDict (blockParticles not run yet)";
        sys = buildSystem(generateParticles(blocksDict, settings, caseDir), settings, blocks, startName);
        time = controls.startTime;
        setUp();
        return;
    }
    startName = startDirectory(caseDir, controls);
    const fs::path start = caseDir / startName;
    const SolverState state = readSolverState(start / "uniform");
    oldTimeFields = fs::exists(start / "U_0"); // readParticleTable checks that all three are there
    sys = buildSystem(readParticleTable(start), settings, blocks, start.string());
    time = std::stod(startName);
    // the exact time, where the state holds it and it rounds to the directory's name (at the
    // case's timePrecision, as the directory was named; a relative 1e-6 missed names rounded
    // at the sixth digit, 4.04062 for 4.0406248, and a resumed run then took other steps)
    if (state.time >= 0.0 && (timeName(state.time, controls.timePrecision) == startName ||
                              std::abs(state.time - time) <= 1e-9 * std::max(1.0, time)))
        time = state.time;
    step = state.step;
    lastDeltaT = state.deltaT;
    if (state.nextId > sys.nextId) sys.nextId = state.nextId;
    sys.counters = state.counters;
    setUp();
}

// Weak compressibility (docs/model.md section 1): the water's density may vary by g H / c0^2 over
// the depth H of water from its lowest particle to its highest level (a particle's, or a level an
// inlet or outlet holds at any time of the run); 1 % of it asks c0 >= 10 sqrt(g H). A slower
// sound is legal (a test may choose it for speed) but compresses the water that much more, which
// the heads and the transient volumes inherit: said once, at the start, at c0's line.
void SolverCase::warnIfSoundTooSlow() const
{
    const auto& f = sys.fluid;
    if (f.size() == 0 || !(sys.gravity() > 0.0)) return;
    const auto [lower, upper] = boundingBox(f.x);
    const double low = lower[1];
    double high = upper[1];
    for (const auto& condition : sys.conditions) high = std::max(high, condition->highestLevel());
    const double H = high - low, c0 = sys.constants.eos.c0;
    const double needed = 10.0 * std::sqrt(sys.gravity() * H);
    if (!(c0 < needed)) return;
    std::ostringstream m;
    m << std::setprecision(3) << "c0 = " << c0
      << " m/s lets the water's density vary by g H / c0^2 = " << 100.0 * sys.gravity() * H / (c0 * c0)
      << " % over its depth H = " << H << " m (from y = " << low << " to the level " << high
      << " m): weak compressibility asks c0 >= 10 sqrt(g H) = " << needed << " m/s, 1 % (docs/model.md section 1)";
    const Dictionary transport = Dictionary::readFile(caseDir / "constant/transportProperties");
    transport.warn(transport.found("c0") ? "c0" : "B", m.str());
}

void SolverCase::setUp()
{
    startStep_ = step;
    warnIfSoundTooSlow();
    rates = makeRateEvaluator(settings.schemes, sys);
    sys.setUpCellLists(rates->support());
    functions =
        makeFunctionObjects(controls.functions, caseDir, time, controls.writeInterval, controls.timePrecision, sys);
}

double SolverCase::nextWriteTime() const
{
    const double start = controls.startTime;
    const double k = std::floor((time - start) / controls.writeInterval + 1e-9) + 1.0;
    return std::min(controls.endTime, start + k * controls.writeInterval);
}

void SolverCase::executeFunctions(bool force)
{
    std::vector<FunctionObject<2>*> due;
    for (auto& f : functions)
        if (f->due(time) || force) due.push_back(f.get());
    if (due.empty()) return;
    sys.fluidCells.build(sys.fluid.x);
    for (auto* f : due) f->write(time, sys, *rates);
}

void SolverCase::writeVtk()
{
    if (!controls.writeVtk) return;
    if (!vtk_) vtk_.emplace(caseDir / "VTK", "particles", time);
    vtk_->add(time, vtkPointDataOf(columnsOf(sys, {}), settings));
}

std::vector<std::string> SolverCase::zoneNames() const
{
    std::vector<std::string> names;
    for (const auto& z : settings.zones) names.push_back(z.name);
    return names;
}

std::filesystem::path SolverCase::writeDivergence()
{
    const fs::path dir = caseDir / "divergence";
    fs::remove_all(dir); // one divergence's states at a time
    const auto write = [&](double t, const ParticleColumns& c, const char* frame) {
        const std::string name = timeName(t, controls.timePrecision);
        writeParticleFields(dir / name, name, c, controls.writePrecision);
        writeVtp(dir / frame, vtkPointDataOf(c, settings));
    };
    if (step > startStep_) // a step of this run led here: its start is the last good state
        write(time - lastDeltaT, stepStartColumnsOf(sys, zoneNames()), "lastGood.vtp");
    write(time, columnsOf(sys, zoneNames()), "failing.vtp");
    return dir;
}

void SolverCase::writeTime()
{
    const std::string name = timeName(time, controls.timePrecision);
    const fs::path dir = caseDir / name;
    if (written_.empty()) removeStaleTemporaryDirectories(caseDir); // left by a run killed while writing
    // the whole directory at once (AtomicFile.H): a kill leaves the old state or the new one
    const fs::path tmp = temporaryDirectoryFor(dir);
    fs::remove_all(tmp);
    writeParticleFields(tmp, name, columnsOf(sys, zoneNames()), controls.writePrecision);
    SolverState s;
    s.time = time;
    s.step = step;
    s.deltaT = lastDeltaT;
    s.nextId = sys.nextId;
    s.counters = sys.counters;
    writeSolverState(tmp / "uniform", name, s);
    replaceDirectory(tmp, dir);
    writeVtk();

    written_.push_back(name);
    if (controls.purgeWrite > 0 && int(written_.size()) > controls.purgeWrite)
    {
        fs::remove_all(caseDir / written_.front());
        written_.erase(written_.begin());
    }
}

} // namespace seep
