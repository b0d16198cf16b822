#include "studies/refmap/size_measures.hpp"

#include <algorithm>
#include <cmath>

namespace cfddem::refmap {

double aspect_ratio(const core::Length3& cell, Dims dims) {
  if (dims == Dims::two_d) return std::max(cell[0], cell[2]) / std::min(cell[0], cell[2]);
  const auto [lo, hi] = std::minmax({cell[0], cell[1], cell[2]});
  return hi / lo;
}

}  // namespace cfddem::refmap
