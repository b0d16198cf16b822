#pragma once
// The normalised residuals that end SIMPLE's iterations in a fluid step (README, "Convergence").
//
// Momentum, per component a (Fluent's scaled residual, sum |r_P| / sum |a_P phi_P|, with the
// local gas speed in place of the component, so that a component zero by symmetry, such as the
// depth of a pseudo-2-D bed, is judged against the flow and not against its own round-off):
//   R_a = sum_P |b_P + sum_nb a_nb u_nb - a_P u_P| / sum_P a_P max(|u|_P, f U_ref)
// with a_P the diagonal before under-relaxation, |u|_P the gas speed at the node (the mean of the
// speeds at the centres of the adjacent cells), U_ref the speed the boundaries impose (the inlet's
// superficial velocity, a moving wall, at least sqrt(|g| dx_min)) and f = kSpeedFloorFraction.
//
// Continuity: the cells' summed mass imbalance over the mass flow through the bed,
//   R_c = sum_cells |d(eps rho)/dt V + sum_faces rho eps_f u A| / (rho U_ref A_ref)
// with A_ref the inlet's area (the bed's cross-section), or for a box with no inlet its largest
// cross-section.
#include <vector>

#include "solver/gas/boundary_set.hpp"
#include "solver/gas/gas_fields.hpp"
#include "solver/gas/gas_properties.hpp"
#include "solver/grid/structured_grid.hpp"

namespace cfddem::gas {

// Share of U_ref below which a node's speed no longer shrinks its momentum scale: a gas at rest
// has no speed of its own to measure its residuals against.
inline constexpr Real kSpeedFloorFraction = 0.01;

// The definition above as resolved_scene.json states it (gas.simple.residual_norm).
inline constexpr const char* kResidualNorm =
    "momentum: sum|r_P| / sum a_P max(|u|_P, 0.01 U_ref), per component; "
    "continuity: sum|cell mass imbalance| / (rho U_ref A_inlet)";

struct ScaledResidual {
  Real absolute = 0;  // sum of |residual|
  Real scale = 0;     // the normalisation above
  Real value() const { return scale > 0 ? absolute / scale : 0; }
};

// |u| at each cell centre, each component the mean of the cell's two faces.
void cell_speeds(const grid::StructuredGrid& grid, const GasFields& fields, std::vector<Real>& speed,
                 int threads = 1);

// rho U_ref A_ref of the continuity residual.
Real reference_mass_flow(const grid::StructuredGrid& grid, const GasProperties& gas, const BoundarySet& boundaries,
                         Real reference_speed);

}  // namespace cfddem::gas
