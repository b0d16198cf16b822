#pragma once
// Assembly of one staggered momentum equation (solver/README.md section 3, model A):
//   d(eps rho u)/dt + div(eps rho u u) = -eps grad p + mu lap u + eps rho g - K u + S
// on the control volume around each a-face (half a volume at the outlet), implicit Euler in
// time, upwind in the matrix with the scheme's deferred correction, central diffusion.
#include "solver/gas/boundary_set.hpp"
#include "solver/gas/convection_scheme.hpp"
#include "solver/gas/gas_fields.hpp"
#include "solver/gas/gas_properties.hpp"
#include "solver/gas/residual_norm.hpp"
#include "solver/gas/stencil_system.hpp"
#include "solver/grid/structured_grid.hpp"

namespace cfddem::gas {

struct MomentumProblem {
  const grid::StructuredGrid& grid;
  const GasProperties& gas;
  const BoundarySet& boundaries;
  const InterphaseSource& source;
  Real inverse_time_step;  // 0 for a steady solve
  Real velocity_relaxation;
  bool consistent_correction;  // SIMPLEC's d (simple_settings.hpp), else SIMPLE's
  // The normalisation of the residual (residual_norm.hpp): the gas speed at each cell centre and
  // the speed below which a node's scale stops shrinking.
  const std::vector<Real>& cell_speed;
  Real speed_floor;
};

// Fills `system` (dims of FaceLayout(axis)) and fields.pressure_coefficient[axis]; returns the
// normalised residual of the current iterate (before under-relaxation; residual_norm.hpp).
ScaledResidual assemble_momentum(const MomentumProblem& problem, const ConvectionScheme& scheme, int axis,
                                 GasFields& fields, StencilSystem& system);

namespace detail {
// The same assembly with every node's convective terms computed at the node, none shared through
// the faces (momentum_faces.hpp): the reference assemble_momentum is tested against, bit for bit.
ScaledResidual assemble_momentum_node_by_node(const MomentumProblem& problem, const ConvectionScheme& scheme, int axis,
                                              GasFields& fields, StencilSystem& system);
}  // namespace detail

// The interphase source S - K u over the domain (N per axis), at the current velocities, each half
// cell with the velocity of its face: all of it (deposited), and the part the momentum equations
// take in (taken_in). Half of each cell next to a fixed face (a wall, the inlet) belongs to no
// control volume along that axis; the source there is held by the boundary (it sets the pressure
// between the face and the cell centre, which the staggered grid does not store).
struct InterphaseForce {
  Vec3 deposited = Vec3::Zero();
  Vec3 taken_in = Vec3::Zero();
};
InterphaseForce interphase_force(const grid::StructuredGrid& grid, const BoundarySet& boundaries,
                                 const InterphaseSource& source, const GasFields& fields);

// Normal velocity prescribed on the fixed faces of axis (walls 0, inlet U_sf / eps).
void apply_fixed_velocities(const grid::StructuredGrid& grid, const BoundarySet& boundaries, int axis,
                            GasFields& fields);

}  // namespace cfddem::gas
