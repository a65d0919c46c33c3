#include "FunctionObject.H"

#include "FlowRate.H"
#include "FreeSurface.H"
#include "Probes.H"
#include "ReferenceError.H"
#include "SectionFlow.H"

namespace seep {

std::vector<std::unique_ptr<FunctionObject<2>>>
makeFunctionObjects(const Dictionary& functions, const std::filesystem::path& caseDir, double startTime,
                    double defaultInterval, int timePrecision, const System<2>& sys)
{
    std::vector<std::unique_ptr<FunctionObject<2>>> out;
    const std::string start = timeName(startTime, timePrecision);
    for (const Entry& e : functions.entries())
    {
        if (!e.isDict()) functions.fail(e.keyword, "each function object is a sub-dictionary: " + e.keyword + " { type ...; }");
        const Dictionary& d = *e.dict;
        const std::string type = d.getWord("type", {"probes", "freeSurface", "flowRate", "sectionFlow", "referenceError"});
        d.getWordOrDefault("writeControl", {"adjustableRunTime", "runTime"}, "adjustableRunTime");
        const double interval = d.getOrDefault<double>("writeInterval", defaultInterval);
        if (!(interval > 0.0)) d.fail("writeInterval", "writeInterval must be positive");
        const auto dir = caseDir / "postProcessing" / e.keyword;
        if (type == "probes")
            out.push_back(std::make_unique<Probes<2>>(e.keyword, d, dir / start, interval, startTime));
        else if (type == "freeSurface")
            out.push_back(std::make_unique<FreeSurface<2>>(e.keyword, d, dir, interval, startTime, timePrecision, sys));
        else if (type == "sectionFlow")
            out.push_back(std::make_unique<SectionFlow<2>>(e.keyword, d, dir / start, interval, startTime, sys));
        else if (type == "referenceError")
            out.push_back(std::make_unique<ReferenceError<2>>(e.keyword, d, caseDir, dir / start, interval, startTime, sys));
        else
        {
            d.checkKeywords({"type", "writeInterval", "writeControl"});
            out.push_back(std::make_unique<FlowRate<2>>(e.keyword, dir / start, interval, startTime, sys));
        }
    }
    return out;
}

} // namespace seep
