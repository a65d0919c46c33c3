/*---------------------------------------------------------------------------*\
Description
    The steady free-surface seepage problem that seepPotentialFoam solves: a rectangular soil block
    of width L on an impermeable base, water at level H1 against its upstream face (x = 0) and at
    H2 < H1 against its downstream face (x = L); above H2 the downstream face is a seepage face.
    Coordinates are the block's own: x from its upstream face, y from its base.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cmath>

namespace seep {

// Flow law in head form: hydraulic gradient i = q/K + b |q| q (Darcy: b = 0). With the drag of
// docs/model.md section 2, K = k g / nu and b = beta / g.
struct SeepageLaw
{
    double K = 1.0; // hydraulic conductivity at vanishing flow [m/s]
    double b = 0.0; // Forchheimer (Ergun) coefficient [s^2/m^2]

    // Effective conductivity q/|i| at gradient |i|: the positive root of b q^2 + q/K - |i| = 0.
    double conductivity(double gradient) const
    {
        if (b == 0.0) return K;
        return 2.0 / (1.0 / K + std::sqrt(1.0 / (K * K) + 4.0 * b * std::abs(gradient)));
    }
    bool linear() const { return b == 0.0; }
};

struct SeepageProblem
{
    double L = 5.0;   // width of the block [m]
    double H1 = 10.0; // upstream water level above the base [m]
    double H2 = 2.0;  // downstream water level above the base [m], 0 <= H2 < H1
    SeepageLaw law;

    // Charny's exact discharge per unit width of the Darcy law.
    double charnyDischarge() const { return law.K * (H1 * H1 - H2 * H2) / (2.0 * L); }
};

} // namespace seep
