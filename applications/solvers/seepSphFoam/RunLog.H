// What seepSphFoam prints: an OpenFOAM-style step summary every logInterval steps and, when
// standard error is a terminal, a progress line with the estimated time left.
#pragma once

#include "System.H"
#include "TimeStepControl.H"

#include <chrono>
#include <ctime>
#include <iostream>

namespace seep {

class RunLog
{
public:
    RunLog(double startTime, double endTime);

    void step(double time, long step, double dt, const char* limit, const System<2>& sys);
    void progress(double time);
    void summary(double time, long steps, const System<2>& sys);

    double executionTime() const; // CPU seconds of the process
    double clockTime() const;     // wall seconds since the start

private:
    double start_, end_;
    std::chrono::steady_clock::time_point wall0_, lastProgress_;
    std::clock_t cpu0_;
    bool terminal_;
};

} // namespace seep
