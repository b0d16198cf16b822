#include "studies/refmap/mesh_advice.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace cfddem::refmap {

namespace {
constexpr double kWholeTolerance = 1e-6;
constexpr const char* kAxis = "xyz";
}  // namespace

MeshAdvice classify_mesh(const core::Length3& domain, const core::Length3& cell, double d_p, Dims dims,
                         const Thresholds& t) {
  MeshAdvice m{dims, cell, {}, effective_size(cell, dims), {}, {}};
  for (int i = 0; i < 3; ++i) {
    if (!(cell[i] > 0.0) || cell[i] > domain[i] * (1.0 + kWholeTolerance)) {
      throw std::invalid_argument("classify_mesh: cell edges must be positive and fit in the domain");
    }
    m.cells_per_axis[i] = domain[i] / cell[i];
    const double whole = std::round(m.cells_per_axis[i]);
    if (std::abs(m.cells_per_axis[i] - whole) > kWholeTolerance * whole) {
      m.notes.push_back(fmt::format("the domain is {:.4g} cells long along {}, not a whole number", m.cells_per_axis[i],
                                    kAxis[i]));
    }
  }
  m.verdict = classify({m.cell_size / d_p, effective_size(domain, dims) / m.cell_size}, t);
  return m;
}

}  // namespace cfddem::refmap
