#include "solver/coupling/gas_at_cells.hpp"

#include "solver/interpolation/cell_gradient.hpp"

namespace cfddem::coupling {

void gas_at_cells(const gas::GasSolver& gas, GasAtCells& out) {
  const auto& g = gas.grid();
  const auto& p = gas.fields().pressure;
  out.velocity.resize(g.cell_count());
  out.pressure_gradient.resize(g.cell_count());
#pragma omp parallel for schedule(static)
  for (std::size_t n = 0; n < g.cell_count(); ++n) {
    const auto cell = g.ijk(n);
    out.velocity[n] = gas.cell_velocity(cell);
    for (int a = 0; a < 3; ++a) out.pressure_gradient[n][a] = interpolation::green_gauss_derivative(g, p, cell, a);
  }
}

}  // namespace cfddem::coupling
