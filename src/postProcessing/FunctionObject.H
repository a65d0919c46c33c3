/*---------------------------------------------------------------------------*\
Description
    Function objects of controlDict's `functions` (OpenFOAM's habit): each is called after
    every step and writes under postProcessing/<name>/ at its own writeInterval (seconds). The
    type is selected at run time from FunctionObjectTable, which each function object's file
    fills with its registration line; each checks its own entries and sample points when it is
    built, before the run writes anything.

Usage
    system/controlDict:
        functions
        {
            gauges { type probes; fields (p U); probeLocations ((1 0.5 0)); writeInterval 0.1; }
        }

    A new function object: a class derived from FunctionObject<2> with a constructor taking
    FunctionObjectArgs, in its own .C file with

        SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(FunctionObjectTable, myType, makeFunctionObject<MyType<2>>)

    (docs/architecture.md, adding a function object).
\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"
#include "RateEvaluator.H"
#include "RunTimeSelectionTable.H"
#include "System.H"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace seep {

// The box around every particle at the start (water, buffers, walls, soil), widened by the
// kernel support (a sample sees the particles within it): where a sample can ever find water,
// but for water rising above it in a case without a lid.
struct SampleExtent
{
    double x0, x1, y0, y1;

    SampleExtent(const System<2>& sys, double support);
    bool empty() const { return x0 > x1; }
    // A point (x, y) beside or below every particle can never see water: an error at `keyword`
    // of d. One above them all (checkY) sees water only if it rises there: a warning.
    void check(const Dictionary& d, const std::string& keyword, const std::string& what, double x, double y,
               bool checkY) const;
    std::string shown() const;
};

// What every function object is built from.
template<int D>
struct FunctionObjectArgs
{
    std::string name;       // the entry's keyword in `functions`
    const Dictionary& dict; // its sub-dictionary
    std::filesystem::path caseDir;
    std::filesystem::path dir;       // postProcessing/<name>
    std::filesystem::path seriesDir; // postProcessing/<name>/<startTime> (OpenFOAM's time series)
    double interval;                 // writeInterval [s]
    double startTime;
    int timePrecision;    // of time names
    const System<D>& sys; // the particles at the start
    const SampleExtent& extent;
};

template<int D>
class FunctionObject
{
public:
    explicit FunctionObject(const FunctionObjectArgs<D>& a) : name_(a.name), interval_(a.interval), next_(a.startTime)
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

using FunctionObjectTable = RunTimeSelectionTable<FunctionObject<2>, const FunctionObjectArgs<2>&>;

template<class T>
std::unique_ptr<FunctionObject<2>> makeFunctionObject(const FunctionObjectArgs<2>& a)
{
    return std::make_unique<T>(a);
}

// Builds the function objects listed in `functions`; `startTime` names the postProcessing
// subdirectory of the time series (OpenFOAM: postProcessing/<name>/<startTime>/).
std::vector<std::unique_ptr<FunctionObject<2>>> makeFunctionObjects(const Dictionary& functions,
                                                                    const std::filesystem::path& caseDir,
                                                                    double startTime, double defaultInterval,
                                                                    int timePrecision, const System<2>& sys);

} // namespace seep
