#include "RunControls.H"

namespace seep {

RunControls readRunControls(const Dictionary& d)
{
    d.checkKeywords(
        {"application",  "startFrom",     "startTime",         "stopAt",         "endTime",        "deltaT",
         "writeControl", "writeInterval", "purgeWrite",        "writeFormat",    "writePrecision", "writeCompression",
         "timeFormat",   "timePrecision", "runTimeModifiable", "adjustTimeStep", "maxCo",          "maxForceCo",
         "maxViscousCo", "maxDragCo",     "maxDeltaT",         "logInterval",    "writeVTK",       "functions",
         "steadyState"});
    // OpenFOAM's scripts read it (getApplication): one of the suite's applications
    d.getWordOrDefault("application", {"seepSphFoam", "seepPotentialFoam", "blockParticles"}, "seepSphFoam");
    RunControls c;
    const std::string from = d.getWordOrDefault("startFrom", {"startTime", "latestTime"}, "startTime");
    c.startFrom = from == "latestTime" ? StartFrom::latestTime : StartFrom::startTime;
    c.startTime = d.getOrDefault<double>("startTime", 0.0);
    c.stopAt = d.getWordOrDefault("stopAt", {"endTime", "steadyState"}, "endTime") == "steadyState"
                   ? StopAt::steadyState
                   : StopAt::endTime;
    if (c.stopAt == StopAt::steadyState)
    {
        if (!d.found("steadyState"))
            d.fail("stopAt", "stopAt steadyState needs a sub-dictionary steadyState { interval; discharge; surface; }");
        const Dictionary& s = d.subDict("steadyState");
        s.checkKeywords({"interval", "discharge", "surface", "checks", "xRange"});
        auto& k = c.steadyState;
        k.interval = s.getOrDefault<double>("interval", k.interval);
        if (!(k.interval > 0.0)) s.fail("interval", "interval must be positive (s of simulated time)");
        k.discharge = s.getOrDefault<double>("discharge", k.discharge);
        if (!(k.discharge > 0.0)) s.fail("discharge", "discharge must be a positive fraction, e.g. 0.01");
        k.surface = s.get<double>("surface");
        if (!(k.surface > 0.0)) s.fail("surface", "surface must be a positive length in m, e.g. 0.05");
        k.checks = s.getOrDefault<int>("checks", k.checks);
        if (k.checks < 1) s.fail("checks", "checks must be at least 1");
        if (s.found("xRange"))
        {
            const auto r = s.getNumbers("xRange", 2);
            if (!(r[1] > r[0])) s.fail("xRange", "xRange (xmin xmax) needs xmax > xmin");
            k.hasXRange = true;
            k.xMin = r[0];
            k.xMax = r[1];
        }
    }
    else if (d.found("steadyState"))
        d.fail("steadyState", "steadyState applies to stopAt steadyState only");
    c.endTime = d.get<double>("endTime");
    if (c.endTime <= c.startTime) d.fail("endTime", "endTime must be larger than startTime");
    d.getWordOrDefault("writeControl", {"adjustableRunTime", "runTime"}, "adjustableRunTime");
    c.writeInterval = d.get<double>("writeInterval");
    if (!(c.writeInterval > 0.0)) d.fail("writeInterval", "writeInterval must be positive");
    d.getWordOrDefault("writeFormat", {"ascii"}, "ascii");
    d.getWordOrDefault("writeCompression", {"off", "no", "false"}, "off");
    d.getWordOrDefault("timeFormat", {"general"}, "general");
    c.writePrecision = d.getOrDefault<int>("writePrecision", 17);
    if (c.writePrecision < 6 || c.writePrecision > 17)
        d.fail("writePrecision", "writePrecision must be between 6 and 17");
    c.timePrecision = d.getOrDefault<int>("timePrecision", 6);
    if (c.timePrecision < 1 || c.timePrecision > 17) d.fail("timePrecision", "timePrecision must be between 1 and 17");
    c.purgeWrite = d.getOrDefault<int>("purgeWrite", 0);
    if (c.purgeWrite < 0) d.fail("purgeWrite", "purgeWrite must be 0 or positive");
    d.getOrDefault<bool>("runTimeModifiable", false);
    if (!d.getOrDefault<bool>("adjustTimeStep", true))
        d.fail("adjustTimeStep", "seepSphFoam always adapts the time step; remove the entry or set it to yes");
    c.logInterval = d.getOrDefault<long>("logInterval", 100);
    if (c.logInterval < 1) d.fail("logInterval", "logInterval must be at least 1");
    c.writeVtk = d.getOrDefault<bool>("writeVTK", true);

    auto positive = [&](const char* key, double deflt) {
        const double v = d.getOrDefault<double>(key, deflt);
        if (!(v > 0.0)) d.fail(key, std::string(key) + " must be positive");
        return v;
    };
    c.timeStep.courant = positive("maxCo", 0.2);
    c.timeStep.force = positive("maxForceCo", 0.25);
    c.timeStep.viscous = positive("maxViscousCo", 0.125);
    c.timeStep.drag = positive("maxDragCo", 0.5);
    c.timeStep.maxDeltaT = positive("maxDeltaT", 1.0);
    c.initialDeltaT = d.getOrDefault<double>("deltaT", 0.0);
    if (d.found("functions")) c.functions = d.subDict("functions");
    return c;
}

} // namespace seep
