/*---------------------------------------------------------------------------*\
Description
    Small fixed-size vectors for positions and velocities; D is the space dimension (2 or 3).
\*---------------------------------------------------------------------------*/
#pragma once

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace seep {

template<int D>
using Vec = Eigen::Matrix<double, D, 1>;

// Single precision, for the rates (Particles.H): each is computed in double and rounded once
// when stored; nothing accumulates in it.
template<int D>
using VecF = Eigen::Matrix<float, D, 1>;

// The smallest box (lower, upper corner) holding every point of x; x must not be empty.
template<int D>
std::pair<Vec<D>, Vec<D>> boundingBox(const std::vector<Vec<D>>& x)
{
    Vec<D> lo = x.front(), hi = x.front();
    for (const auto& xi : x)
    {
        lo = lo.cwiseMin(xi);
        hi = hi.cwiseMax(xi);
    }
    return {lo, hi};
}

} // namespace seep
