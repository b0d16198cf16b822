#pragma once
// Mass flow through the inlet and the outlet, and the normalised net mass flow rate of the
// seed's Eq. 15: psi_m = |sum of the inlet and outlet mass flow rates| / inlet mass flow rate,
// with Lambda_f = rho u . A_f eps_f. Gas stored in the bed (d(eps)/dt != 0) makes psi_m > 0
// legitimately; `storage_rate` is what continuity says that should be.
#include "solver/gas/boundary_set.hpp"
#include "solver/gas/gas_fields.hpp"
#include "solver/grid/structured_grid.hpp"

namespace cfddem::gas {

struct MassFlow {
  Real inlet = 0;         // kg/s into the box through z_lo
  Real outlet = 0;        // kg/s out of the box through z_hi
  Real storage_rate = 0;  // kg/s: sum of rho V d(eps)/dt over cells
  // Eq. 15; 0 for a box with no inlet.
  Real psi_m() const;
};

MassFlow mass_flow(const grid::StructuredGrid& grid, const GasFields& fields, Real density, Real inverse_time_step);

}  // namespace cfddem::gas
