/*---------------------------------------------------------------------------*\
Description
    system/controlDict: times, writing, the adaptive time step and the function objects.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"
#include "TimeStepControl.H"

#include <string>

namespace seep {

enum class StartFrom { startTime, latestTime };
enum class StopAt { endTime, writeNow, noWriteNow, steadyState };

// `stopAt steadyState;` with the sub-dictionary `steadyState` (the test itself: seepSphFoam's
// SteadyState.H): every `interval` s the mean discharges of three sections across xRange and the
// free surface over it are compared with the previous check's; steady when, `checks` times in a
// row, the sections agree and their mean changed within `discharge` (relative) and the surface
// moved by at most `surface` (m, RMS). endTime stays the upper bound.
struct SteadyStateCriteria
{
    double interval = 5.0;
    double discharge = 0.01;
    double surface = 0.0; // m; required
    int checks = 2;
    bool hasXRange = false;
    double xMin = 0.0, xMax = 0.0;
};

struct RunControls
{
    StartFrom startFrom = StartFrom::startTime;
    double startTime = 0.0;
    double endTime = 1.0;
    StopAt stopAt = StopAt::endTime;
    SteadyStateCriteria steadyState;
    double writeInterval = 0.1; // seconds of simulated time (writeControl adjustableRunTime)
    int writePrecision = 17;    // significant digits of the field files (17: exact restart)
    int timePrecision = 6;      // digits of the time-directory names
    int purgeWrite = 0;         // keep only the last N time directories (0: all)
    long logInterval = 100;     // print the step summary every N steps
    bool writeVtk = true;
    TimeStepCoefficients timeStep;
    double initialDeltaT = 0.0; // 0: the first step is the adaptive one
    Dictionary functions;       // sub-dictionary `functions`, empty when absent
};

RunControls readRunControls(const Dictionary& controlDict);

} // namespace seep
