#include "solver/gas/pressure_correction.hpp"

#include <algorithm>
#include <cmath>

#include "solver/gas/face_layout.hpp"
#include "solver/gas/parallel_loop.hpp"

namespace cfddem::gas {

namespace {
// Mean void fraction of the cells on either side of face q of layout b (one cell on a boundary).
Real face_void_fraction(const Index3& cells, int b, Index3 q, const std::vector<Real>& eps) {
  const int m = q[b];
  Real sum = 0;
  int count = 0;
  if (m > 0) {
    q[b] = m - 1;
    sum += eps[cell_linear(cells, q)];
    ++count;
  }
  if (m < cells[b]) {
    q[b] = m;
    sum += eps[cell_linear(cells, q)];
    ++count;
  }
  return sum / count;
}
}  // namespace

void update_mass_fluxes(const grid::StructuredGrid& grid, const GasProperties& gas, GasFields& f, int threads) {
  const Index3& cells = grid.cells();
  for (int b = 0; b < 3; ++b) {
    const FaceLayout layout(cells, b);
    const Real scale = gas.density * grid.face_area(b);
#pragma omp parallel for collapse(2) schedule(static) num_threads(threads) if (threads > 1)
    for (int k = 0; k < layout.dims[2]; ++k)
      for (int j = 0; j < layout.dims[1]; ++j)
        for (int i = 0; i < layout.dims[0]; ++i) {
          const Index3 q{i, j, k};
          const std::size_t n = layout.linear(q);
          f.mass_flux[b][n] = scale * face_void_fraction(cells, b, q, f.void_fraction) * f.velocity[b][n];
        }
  }
}

ScaledResidual assemble_pressure_correction(const grid::StructuredGrid& grid, const GasProperties& gas,
                                            const BoundarySet& bc, Real inverse_time_step, const GasFields& f,
                                            StencilSystem& sys, Real reference_flow, int threads) {
  const Index3& cells = grid.cells();
  const std::array<FaceLayout, 3> layouts{FaceLayout(cells, 0), FaceLayout(cells, 1), FaceLayout(cells, 2)};
  const bool pin_first_cell = !bc.has_outlet();
  const Real storage_scale = gas.density * grid.cell_volume() * inverse_time_step;
  LayerSums sums(cells[2]);
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (int k = 0; k < cells[2]; ++k) {
    Real absolute = 0;
    for (int j = 0; j < cells[1]; ++j)
      for (int i = 0; i < cells[0]; ++i) {
        const Index3 c{i, j, k};
        const std::size_t n = cell_linear(cells, c);
        const Real storage = storage_scale * (f.void_fraction[n] - f.void_fraction_old[n]);
        Real imbalance = storage, diag = 0;
        for (int b = 0; b < 3; ++b)
          for (int high = 0; high < 2; ++high) {
            Index3 q = c;
            q[b] += high;
            const std::size_t face = layouts[b].linear(q);
            const Real flux = f.mass_flux[b][face];
            imbalance += high ? flux : -flux;
            const Real coupling = gas.density * face_void_fraction(cells, b, q, f.void_fraction) * grid.face_area(b) *
                                  f.pressure_coefficient[b][face];
            const int next = c[b] + (high ? 1 : -1);
            const bool has_cell = next >= 0 && next < cells[b];
            Index3 other = c;
            other[b] = next;
            const bool known = !has_cell || (pin_first_cell && cell_linear(cells, other) == 0);
            sys.neighbour[2 * b + high][n] = known ? 0 : coupling;
            diag += coupling;
          }
        absolute += std::abs(imbalance);
        if (pin_first_cell && n == 0) {
          for (auto& a : sys.neighbour) a[n] = 0;
          sys.diagonal[n] = 1;
          sys.rhs[0] = 0;
          continue;
        }
        sys.diagonal[n] = diag;
        sys.rhs[static_cast<Eigen::Index>(n)] = -imbalance;
      }
    sums.set(k, absolute, 0);
  }
  return {sums.total().first, reference_flow};
}

void correct_velocity_and_pressure(const grid::StructuredGrid& grid, const Vector& pc, Real alpha_p, GasFields& f,
                                   int threads) {
  const Index3& cells = grid.cells();
  for (int a = 0; a < 3; ++a) {
    const FaceLayout layout(cells, a);
#pragma omp parallel for collapse(2) schedule(static) num_threads(threads) if (threads > 1)
    for (int k = 0; k < layout.dims[2]; ++k)
      for (int j = 0; j < layout.dims[1]; ++j)
        for (int i = 0; i < layout.dims[0]; ++i) {
          Index3 q{i, j, k};
          const std::size_t n = layout.linear(q);
          const Real d = f.pressure_coefficient[a][n];
          if (d == 0) continue;
          const int m = q[a];
          q[a] = m - 1;
          const Real lo = pc[static_cast<Eigen::Index>(cell_linear(cells, q))];
          q[a] = m;
          const Real hi = m < cells[a] ? pc[static_cast<Eigen::Index>(cell_linear(cells, q))] : 0;
          f.velocity[a][n] += d * (lo - hi);
        }
  }
  const auto count = static_cast<long>(f.pressure.size());
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (long n = 0; n < count; ++n) f.pressure[n] += alpha_p * pc[n];
}

}  // namespace cfddem::gas
