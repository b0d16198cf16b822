#pragma once
// The divergence of the gas's viscous stress tensor at a cell, for the term audit of the seed's
// Appendix A: tau_f = mu [grad u + (grad u)^T] + (lambda - 2/3 mu)(div u) I (Eq. A2) with lambda = 0,
// whose divergence for constant mu is
//   div tau_f = mu (lap u + grad(div u) / 3).
// Second-order differences of the cell-centred field: central in the interior, the nearest
// three-cell stencil at the ends (exact for quadratic fields everywhere). An axis with fewer than
// three cells cannot resolve a second derivative along itself, which is taken as zero there (the
// wall layer of a pseudo-2-D bed's two cells in depth is not seen). Probes read state and never write it.
#include <vector>

#include "solver/core/types.hpp"
#include "solver/grid/structured_grid.hpp"

namespace cfddem::probes {

// `velocity` holds one vector per cell (grid.linear order), m/s; viscosity in Pa s; returns N/m^3.
core::Vec3 viscous_stress_divergence(const grid::StructuredGrid& grid, const std::vector<core::Vec3>& velocity,
                                     core::Real viscosity, const core::Index3& cell);

}  // namespace cfddem::probes
