#pragma once
// Scalar and vector types shared by every solver module. SI units throughout.
#include <array>

#include <Eigen/Core>

namespace cfddem::core {

using Real = double;
using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Index3 = std::array<int, 3>;

inline constexpr int kDims = 3;  // axes: 0 = x (width), 1 = y (depth), 2 = z (vertical, gravity along -z)

}  // namespace cfddem::core
