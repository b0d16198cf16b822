#pragma once
// The term audit of the seed's Appendices A and B on one tracked particle (scene probes.tracked_particle):
// per row of series.csv the fluid forces on it, normalised by its weight m g,
//   tracked_drag               |V beta/(1-eps) (u - v)|, the drag the coupling applied (Eqs. 7-9)
//   tracked_pressure_gradient  |V grad p|, grad p of the holding cell (Green-Gauss, Eq. 12)
//   tracked_viscous_stress     |V div tau_f|, tau_f of Eq. A2 from the gas velocity around the holding cell
// and its torques, normalised by m g r,
//   tracked_tangential_torque      |the engine's contact torque on it| (tangential forces only while
//                                  rolling resistance is off; with it on, the rolling torque is included)
//   tracked_rolling_torque_per_mu  |Eq. B1 with mu_r = 1|: the rolling torque for any mu_r is mu_r times this.
// Built only when a scene asks for it; reads the solver's state and never writes it.
#include <string>
#include <vector>

#include "solver/coupling/coupled_solver.hpp"

namespace cfddem::simulation {

class TrackedParticleProbe {
 public:
  // `index` into the particle list at t = 0 (before the first step reorders it). Throws
  // core::InputError("scene.probes.tracked_particle", ...) when the bed has no such particle.
  TrackedParticleProbe(const coupling::CoupledSolver& solver, int index, core::Real viscosity);

  static const std::vector<std::string>& columns();
  // One value per column, in columns() order.
  std::vector<double> sample(const coupling::CoupledSolver& solver);

 private:
  int id_;  // the particle's stable id
  core::Real viscosity_;
  std::vector<core::Vec3> cell_velocity_;  // scratch, reused every row
};

}  // namespace cfddem::simulation
