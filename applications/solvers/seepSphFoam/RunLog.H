// What seepSphFoam prints: an OpenFOAM-style step summary every logInterval steps, when
// standard error is a terminal a progress line with the estimated time left, and at the end the
// run's speed: particle-steps per second (all particles: water, buffer, wall and soil, as
// DualSPHysics counts them), microseconds per step, and peak memory per particle.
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
    RunLog(double startTime, double endTime, int evaluationsPerStep);

    void step(double time, long step, double dt, const char* limit, const System<2>& sys);
    // After each step: counts it and shows the progress line.
    void advanced(double time, const System<2>& sys);
    void summary(double time, long steps, const System<2>& sys);

    double executionTime() const; // CPU seconds of the process
    double clockTime() const;     // wall seconds since the start

private:
    double start_, end_;
    int evaluationsPerStep_;
    long steps_ = 0;
    double particleSteps_ = 0.0;
    std::chrono::steady_clock::time_point wall0_, lastProgress_;
    std::clock_t cpu0_;
    bool terminal_;
};

} // namespace seep
