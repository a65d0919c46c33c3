/*---------------------------------------------------------------------------*\
Description
    What the block types share: boxes read from `box (x0 y0) (x1 y1)`, the dp lattice that fills
    them, the checks that a box is a whole number of dp and resolved by the kernel support, the
    hydrostatic state of water below a level, and a soil block's zone.

    Lattice points lie at lo + (i + 1/2) dp, so that blocks that touch fill space without gaps or
    overlaps (blocks/BlockOverlaps.H relies on it).
\*---------------------------------------------------------------------------*/
#pragma once

#include "CaseSettings.H"
#include "Dictionary.H"

#include <array>
#include <string>
#include <vector>

namespace seep {

struct Box2
{
    std::array<double, 2> lower{}, upper{};
};

// `key (x0 y0) (x1 y1);` (also inside one more pair of parentheses): the two corners.
std::vector<std::vector<double>> readCorners(const Dictionary& b, const std::string& key);

// `box (x0 y0) (x1 y1);` with the second corner above and right of the first.
Box2 readBox(const Dictionary& b);

// Lattice points (i + 1/2) dp inside [lo, hi) along one axis, measured from lo.
std::vector<double> lattice(double lo, double hi, double dp);

// Fails at `key` unless `length` is a whole number of dp.
void requireMultiple(const Dictionary& b, const char* key, double length, double dp);
// Both sides of the box a whole number of dp.
void requireMultiples(const Dictionary& b, const Box2& box, double dp);

// A block thinner than the kernel support is a feature dp does not resolve: a warning at `box`
// with the dp that would resolve it.
void warnIfUnresolved(const Dictionary& b, const std::string& name, const std::string& what, double thickness,
                      double dp, int support);
double thinnest(const Box2& box);

// Pressure and density of water at height y below a free surface at `level` (zero above it).
void hydrostatic(const CaseSettings& s, double level, double y, double& p, double& rho);

// The zone a soil block names; an unknown name is an error with the nearest defined one suggested.
const SoilZone& soilZone(const Dictionary& b, const CaseSettings& settings);

// The dp layers of the kernel support, ceil(2h/dp); with pore water, of the largest h water
// takes in the case's soil (soil/SoilCoupling.H).
int supportLayers(const CaseSettings& s);
// Why supportLayers is what it is, for a message: empty, or the pore water's widest h.
std::string supportNote(const CaseSettings& s);

} // namespace seep
