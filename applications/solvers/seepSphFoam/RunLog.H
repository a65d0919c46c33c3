/*---------------------------------------------------------------------------*\
Description
    What seepSphFoam prints: an OpenFOAM-style step summary every logInterval steps, when
    standard error is a terminal a progress line with the estimated time left, and at the end the
    run's speed: particle-steps per second (all particles: water, buffer, wall and soil, as
    DualSPHysics counts them), microseconds per step, peak memory per particle, and the wall time
    spent writing time directories and VTK frames.
\*---------------------------------------------------------------------------*/
#pragma once

#include "System.H"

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
    // Runs write() (a time directory, a VTK frame) and counts its wall time.
    template<class Write>
    void output(Write&& write)
    {
        const auto t0 = std::chrono::steady_clock::now();
        write();
        writeSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++writes_;
    }

    double executionTime() const; // CPU seconds of the process
    double clockTime() const;     // wall seconds since the start

private:
    double start_, end_;
    int evaluationsPerStep_;
    long steps_ = 0;
    double particleSteps_ = 0.0;
    double writeSeconds_ = 0.0;
    long writes_ = 0;
    std::chrono::steady_clock::time_point wall0_, lastProgress_;
    std::clock_t cpu0_;
    bool terminal_;
};

} // namespace seep
