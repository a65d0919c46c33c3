// Small fixed-size vectors for positions and velocities; D is the space dimension (2 or 3).
#pragma once

#include <Eigen/Core>

namespace seep {

template<int D>
using Vec = Eigen::Matrix<double, D, 1>;

} // namespace seep
