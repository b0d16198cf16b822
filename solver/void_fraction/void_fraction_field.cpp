#include "solver/void_fraction/void_fraction_field.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::void_fraction {

EpsClamp EpsClamp::at(core::Real minimum) {
  if (!std::isfinite(minimum) || minimum < 0 || minimum >= 1) {
    throw core::InputError("void_fraction.clamp", fmt::format("{}", minimum), "must lie in [0, 1)");
  }
  return EpsClamp{minimum};
}

void assemble_void_fraction(const grid::StructuredGrid& grid, const CellWeights& weights, const EpsClamp& clamp,
                            VoidFractionField& out) {
  const std::size_t cells = grid.cell_count();
  out.solid_volume.assign(cells, 0);
  out.eps.resize(cells);
  for (std::size_t e = 0; e < weights.cells.size(); ++e) out.solid_volume[weights.cells[e]] += weights.volumes[e];
  out.outside_volume = 0;
  for (core::Real v : weights.outside_volumes) out.outside_volume += v;
  const core::Real dv = grid.cell_volume();
  out.min_eps_unclamped = 1;
  out.removed_by_clamp = 0;
  out.clamped_cells = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    const core::Real eps = 1 - out.solid_volume[c] / dv;
    out.min_eps_unclamped = std::min(out.min_eps_unclamped, eps);
    if (clamp.active() && eps < clamp.minimum) {
      out.removed_by_clamp += out.solid_volume[c] - (1 - clamp.minimum) * dv;
      ++out.clamped_cells;
      out.eps[c] = clamp.minimum;
    } else {
      out.eps[c] = eps;
    }
  }
}

}  // namespace cfddem::void_fraction
