#pragma once
// What every fluid step reports: SIMPLE iterations, the final normalised residuals and the
// normalised net mass flow rate psi_m (seed Eq. 15).
#include <array>

#include "solver/gas/mass_flow.hpp"

namespace cfddem::gas {

struct StepReport {
  long step = 0;
  int iterations = 0;
  bool converged = false;
  std::array<Real, 3> momentum_residual{};  // x, y, z; 0 for a component with no unknowns
  Real continuity_residual = 0;
  MassFlow mass_flow;
  Real psi_m = 0;
  int pressure_solver_iterations = 0;  // total over the step
  // The momentum source from the particles at the end of the step, N: all of it, and the part
  // the momentum equations took in (momentum_assembly.hpp interphase_force).
  core::Vec3 interphase_force = core::Vec3::Zero();
  core::Vec3 interphase_force_taken_in = core::Vec3::Zero();
};

}  // namespace cfddem::gas
