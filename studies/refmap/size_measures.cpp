#include "studies/refmap/size_measures.hpp"

#include <algorithm>
#include <cmath>

namespace cfddem::refmap {

std::string_view to_string(Dims dims) { return dims == Dims::three_d ? "3d" : "2d"; }

double effective_size(const core::Length3& l, Dims dims) {
  return dims == Dims::three_d ? std::cbrt(l[0] * l[1] * l[2]) : std::sqrt(l[0] * l[2]);
}

double aspect_ratio(const core::Length3& cell, Dims dims) {
  if (dims == Dims::two_d) return std::max(cell[0], cell[2]) / std::min(cell[0], cell[2]);
  const auto [lo, hi] = std::minmax({cell[0], cell[1], cell[2]});
  return hi / lo;
}

}  // namespace cfddem::refmap
