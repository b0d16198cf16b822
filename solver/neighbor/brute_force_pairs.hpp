#pragma once
// The test oracle for neighbour lists: every pair (i < j) with |x_i - x_j| < r_i + r_j + skin,
// found by checking all N(N-1)/2 pairs, in lexicographic order.
#include <utility>
#include <vector>

#include "solver/core/types.hpp"

namespace cfddem::neighbor {

std::vector<std::pair<int, int>> brute_force_pairs(const std::vector<core::Vec3>& positions,
                                                   const std::vector<core::Real>& radii, core::Real skin);

}  // namespace cfddem::neighbor
