#include "solver/core/size_measure.hpp"

#include <algorithm>
#include <cmath>

namespace cfddem::core {

std::string_view to_string(SizeDims dims) { return dims == SizeDims::three_d ? "3d" : "2d"; }

double effective_size(const Length3& l, SizeDims dims) {
  return dims == SizeDims::three_d ? std::cbrt(l[0] * l[1] * l[2]) : std::sqrt(l[0] * l[2]);
}

SizeDims mesh_size_dims(const Count3& cells) { return cells[1] == 1 ? SizeDims::two_d : SizeDims::three_d; }

std::string_view mesh_size_dims_reason(SizeDims dims) {
  return dims == SizeDims::two_d ? "one cell spans the depth (y): area-based sizes, as the seed rates 2-D and "
                                   "pseudo-2-D cases (Table 4)"
                                 : "more than one cell in depth: volume-based sizes (Eq. 14)";
}

SizeDims sweep_size_dims(const std::vector<Count3>& grids) {
  return std::all_of(grids.begin(), grids.end(), [](const Count3& n) { return n[1] == 1; }) ? SizeDims::two_d
                                                                                          : SizeDims::three_d;
}

SizeRatios size_ratios(const Length3& domain, const Count3& cells, double particle_diameter, SizeDims dims) {
  const Length3 cell{domain[0] / cells[0], domain[1] / cells[1], domain[2] / cells[2]};
  const double s_c = effective_size(cell, dims);
  return {s_c / particle_diameter, effective_size(domain, dims) / s_c};
}

}  // namespace cfddem::core
