#include "solver/gas/residual_norm.hpp"

#include <algorithm>
#include <cmath>

#include "solver/gas/cell_velocity.hpp"

namespace cfddem::gas {

void cell_speeds(const grid::StructuredGrid& grid, const GasFields& f, std::vector<Real>& speed, int threads) {
  const Index3& cells = grid.cells();
  const std::array<FaceLayout, 3> layouts = face_layouts(cells);
  speed.resize(grid.cell_count());
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (int k = 0; k < cells[2]; ++k)
    for (int j = 0; j < cells[1]; ++j)
      for (int i = 0; i < cells[0]; ++i) {
        const Index3 c{i, j, k};
        speed[cell_linear(cells, c)] = cell_centre_velocity(layouts, f, c).norm();
      }
}

Real reference_mass_flow(const grid::StructuredGrid& grid, const GasProperties& gas, const BoundarySet& boundaries,
                         Real reference_speed) {
  const Index3& cells = grid.cells();
  std::array<Real, 3> cross_section{};
  for (int a = 0; a < 3; ++a) cross_section[a] = grid.face_area(a) * static_cast<Real>(grid.cell_count() / cells[a]);
  const Real area = boundaries.has_inlet() ? inlet_area(grid, boundaries.bottom())
                                           : *std::max_element(cross_section.begin(), cross_section.end());
  return gas.density * reference_speed * area;
}

}  // namespace cfddem::gas
