#include "solver/neighbor/brute_force_pairs.hpp"

namespace cfddem::neighbor {

std::vector<std::pair<int, int>> brute_force_pairs(const std::vector<core::Vec3>& positions,
                                                   const std::vector<core::Real>& radii, core::Real skin) {
  std::vector<std::pair<int, int>> pairs;
  const int n = static_cast<int>(positions.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const core::Real reach = radii[i] + radii[j] + skin;
      if ((positions[i] - positions[j]).squaredNorm() < reach * reach) pairs.emplace_back(i, j);
    }
  return pairs;
}

}  // namespace cfddem::neighbor
