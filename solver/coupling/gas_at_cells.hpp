#pragma once
// The gas state as cell-centred fields, the form the interpolation to particles reads:
// velocity (mean of the two staggered faces per axis), pressure gradient (Green-Gauss of
// the holding cell, seed Eq. 12) and void fraction.
#include <vector>

#include "solver/gas/gas_solver.hpp"

namespace cfddem::coupling {

struct GasAtCells {
  std::vector<core::Vec3> velocity;           // interstitial gas velocity u, m/s
  std::vector<core::Vec3> pressure_gradient;  // Pa/m
};

void gas_at_cells(const gas::GasSolver& gas, GasAtCells& out);

}  // namespace cfddem::coupling
