#include "solver/gas/mass_flow.hpp"

#include <cmath>

#include "solver/gas/face_layout.hpp"

namespace cfddem::gas {

Real MassFlow::psi_m() const { return inlet > 0 ? std::abs(inlet - outlet) / inlet : Real(0); }

MassFlow mass_flow(const grid::StructuredGrid& grid, const GasFields& f, Real density, Real inverse_time_step) {
  MassFlow flow;
  const FaceLayout z(grid.cells(), 2);
  const int top = grid.cells(2);
  for (int j = 0; j < z.dims[1]; ++j)
    for (int i = 0; i < z.dims[0]; ++i) {
      flow.inlet += f.mass_flux[2][z.linear({i, j, 0})];
      flow.outlet += f.mass_flux[2][z.linear({i, j, top})];
    }
  Real stored = 0;
  for (std::size_t n = 0; n < f.void_fraction.size(); ++n) stored += f.void_fraction[n] - f.void_fraction_old[n];
  flow.storage_rate = density * grid.cell_volume() * inverse_time_step * stored;
  return flow;
}

}  // namespace cfddem::gas
