#pragma once
// Fluid values at particle positions: the scheme is chosen once per call (std::visit)
// and the loop over points runs typed on it (solver/README.md section 9), shared among
// the OpenMP threads (each point is independent, so any thread count gives the same values).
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
        const auto n = static_cast<long>(points.size());
#pragma omp parallel for schedule(static)
        for (long p = 0; p < n; ++p) {
          const auto q = static_cast<std::size_t>(p);
          out[q] = typed.at(g, field, points[q]);
        }
      },
      scheme);
}

}  // namespace cfddem::interpolation
