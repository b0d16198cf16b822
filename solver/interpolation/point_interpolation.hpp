#pragma once
// Fluid values at particle positions: the scheme is chosen once per call (std::visit)
// and the loop over points runs typed on it (DESIGN.md "Selecting physics").
#include <variant>
#include <vector>

#include "solver/interpolation/cell_gradient.hpp"
#include "solver/interpolation/trilinear.hpp"

namespace cfddem::interpolation {

using Scheme = std::variant<CellGradient, Trilinear>;

// out[p] = field interpolated at points[p]; T is Real or Vec3 (a cell-centred field).
template <class T>
void interpolate(const Scheme& scheme, const grid::StructuredGrid& g, const std::vector<T>& field,
                 const std::vector<Vec3>& points, std::vector<T>& out) {
  out.resize(points.size());
  std::visit(
      [&](const auto& typed) {
        for (std::size_t p = 0; p < points.size(); ++p) out[p] = typed.at(g, field, points[p]);
      },
      scheme);
}

}  // namespace cfddem::interpolation
