#include "solver/void_fraction/kernel_smoothing.hpp"

#include <cmath>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "solver/void_fraction/sphere_box_overlap.hpp"

namespace cfddem::void_fraction {

KernelSmoothing::KernelSmoothing(core::Real support_over_diameter) : support_over_diameter_(support_over_diameter) {
  if (!std::isfinite(support_over_diameter) || !(support_over_diameter > 0)) {
    throw core::InputError("kernel.support_over_diameter", fmt::format("{}", support_over_diameter),
                           "must be finite and positive");
  }
}

void KernelSmoothing::map(const CellLocator& at, const core::Vec3& centre, core::Real radius,
                          WeightBuffer& out) const {
  const grid::StructuredGrid& g = at.grid();
  const core::Real h = support_over_diameter_ * 2 * radius;
  const std::size_t first = out.cells.size();
  core::Real total = 0;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = at.cell(a, centre[a] - h);
    hi[a] = at.cell(a, centre[a] + h);
  }
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const core::Real s2 = (g.cell_centre({i, j, k}) - centre).squaredNorm() / (h * h);
        if (s2 >= 1) continue;
        const core::Real w = (1 - s2) * (1 - s2) * (1 - s2);
        out.add(g.linear(i, j, k), w);
        total += w;
      }
  const core::Real volume = sphere_volume(radius);
  if (total > 0) {
    for (std::size_t e = first; e < out.cells.size(); ++e) out.volumes[e] *= volume / total;
  } else {
    out.add(at.holding_cell(centre), volume);
  }
  out.finish_particle(first, 0);
}

}  // namespace cfddem::void_fraction
