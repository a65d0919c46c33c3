// Function objects of controlDict's `functions` (OpenFOAM's habit): each is called after every
// step and writes under postProcessing/<name>/ at its own writeInterval (seconds).
#pragma once

#include "Dictionary.H"
#include "FieldFile.H"
#include "RateEvaluator.H"
#include "System.H"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace seep {

template<int D>
class FunctionObject
{
public:
    FunctionObject(std::string name, double writeInterval, double startTime)
        : name_(std::move(name)), interval_(writeInterval), next_(startTime)
    {}
    virtual ~FunctionObject() = default;

    const std::string& name() const { return name_; }
    // True when `time` has reached this object's next write time (then advances it).
    bool due(double time)
    {
        if (time + 1e-9 * interval_ < next_) return false;
        while (next_ <= time + 1e-9 * interval_) next_ += interval_;
        return true;
    }
    // Writes its data for `time`. The fluid cell list of `sys` is up to date when called.
    virtual void write(double time, const System<D>& sys, const RateEvaluator<D>& kernel) = 0;

private:
    std::string name_;
    double interval_;
    double next_;
};

// Builds the function objects listed in `functions`; `startTime` names the postProcessing
// subdirectory of the time series (OpenFOAM: postProcessing/<name>/<startTime>/).
std::vector<std::unique_ptr<FunctionObject<2>>>
makeFunctionObjects(const Dictionary& functions, const std::filesystem::path& caseDir, double startTime,
                    double defaultInterval, int timePrecision, const System<2>& sys);

} // namespace seep
