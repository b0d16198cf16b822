#pragma once
// The momentum the particles return to the gas, F = sum_i w_ic f_d,i / dV_c (PHYSICS.md
// section 3), split with the same fractional volumes w_ic as the void fraction. The gas feels
// -K u + S per cell: semi-implicit K = sum w c / dV and S = sum w c v / dV, so the drag is
// implicit in u as well (seed Eq. 13); explicit K = 0 and S = -sum w c (u_i - v_i) / dV.
#include <vector>

#include "solver/coupling/coupling_settings.hpp"
#include "solver/gas/gas_fields.hpp"
#include "solver/grid/structured_grid.hpp"
#include "solver/void_fraction/cell_weights.hpp"

namespace cfddem::coupling {

// Scratch kept between calls, so a fluid step allocates nothing.
struct ExchangeWork {
  std::vector<core::Vec3> per_particle;
  std::vector<core::Vec3> per_cell;
};

// c, u and v per particle in the order of `weights`.
void momentum_exchange(const CouplingSettings& settings, const grid::StructuredGrid& grid,
                       const void_fraction::CellWeights& weights, const std::vector<core::Real>& drag_coefficient,
                       const std::vector<core::Vec3>& gas_velocity, const std::vector<core::Vec3>& particle_velocity,
                       ExchangeWork& work, gas::InterphaseSource& out);

}  // namespace cfddem::coupling
