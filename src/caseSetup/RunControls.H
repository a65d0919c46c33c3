// system/controlDict: times, writing, the adaptive time step and the function objects.
#pragma once

#include "Dictionary.H"
#include "TimeStepControl.H"

#include <string>

namespace seep {

enum class StartFrom { startTime, latestTime };
enum class StopAt { endTime, writeNow, noWriteNow };

struct RunControls
{
    StartFrom startFrom = StartFrom::startTime;
    double startTime = 0.0;
    double endTime = 1.0;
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
