#pragma once
// The pressure-correction step of SIMPLE (Patankar 1980, section 6.7) for the continuity
// equation with void fraction, d(eps)/dt + div(eps u) = 0 (solver/README.md section 3):
// u' = d (p'_lo - p'_hi) on each free face, p' = 0 at the outlet plane, and a pinned cell
// when the box is closed.
#include "solver/gas/boundary_set.hpp"
#include "solver/gas/gas_fields.hpp"
#include "solver/gas/gas_properties.hpp"
#include "solver/gas/momentum_assembly.hpp"
#include "solver/gas/stencil_system.hpp"
#include "solver/grid/structured_grid.hpp"

namespace cfddem::gas {

// Each loop runs on `threads` OpenMP threads (the caller decides whether the grid is big enough).

// Face mass fluxes rho eps_f u A from the velocities (eps_f: mean of the adjacent cells).
void update_mass_fluxes(const grid::StructuredGrid& grid, const GasProperties& gas, GasFields& fields,
                        int threads = 1);

// Fills the p' system (cell dims); returns the continuity residual: sum of |mass imbalance|
// over cells, over reference_mass_flow (residual_norm.hpp).
ScaledResidual assemble_pressure_correction(const grid::StructuredGrid& grid, const GasProperties& gas,
                                            const BoundarySet& boundaries, Real inverse_time_step,
                                            const GasFields& fields, StencilSystem& system, Real reference_mass_flow,
                                            int threads = 1);

// Applies u += d (p'_lo - p'_hi) and p += alpha_p p'.
void correct_velocity_and_pressure(const grid::StructuredGrid& grid, const Vector& correction, Real pressure_relaxation,
                                   GasFields& fields, int threads = 1);

}  // namespace cfddem::gas
