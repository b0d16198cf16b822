#pragma once
// The momentum the particles return to the gas, F = sum_i w_ic f_d,i / dV_c (solver/README.md
// section 3), split with the same fractional volumes w_ic as the void fraction. The gas feels
// -K u + S per cell: semi-implicit K = sum w c / dV and S = sum w c v / dV, so the drag is
// implicit in u as well (seed Eq. 13); explicit K = 0 and S = -sum w f_d / dV with the drag f_d the
// particle received over the DEM sub-steps, so the gas loses exactly what the particles gained.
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

// Semi-implicit: K and S from c and v per particle in the order of `weights`.
void implicit_momentum_exchange(const grid::StructuredGrid& grid, const void_fraction::CellWeights& weights,
                                const std::vector<core::Real>& drag_coefficient,
                                const std::vector<core::Vec3>& particle_velocity, ExchangeWork& work,
                                gas::InterphaseSource& out);

// Explicit: S = -sum w f_d / dV from the drag f_d each particle received, in the order of `weights`.
void explicit_momentum_exchange(const grid::StructuredGrid& grid, const void_fraction::CellWeights& weights,
                                const std::vector<core::Vec3>& drag, ExchangeWork& work, gas::InterphaseSource& out);

}  // namespace cfddem::coupling
