#pragma once
// The gas phase of the CFD-DEM solver: incompressible gas of constant density in a void
// fraction field eps(x, t) on a staggered (MAC) structured grid, first-order implicit in time,
// SIMPLE pressure-velocity coupling iterated per fluid step to the normalised residuals
// of residual_norm.hpp.
//
// Staggered rather than collocated + Rhie-Chow: on a structured box the MAC arrangement couples
// pressure and velocity without interpolation tricks (no checkerboard, no dependence of the
// converged answer on dt or the relaxation factors), and its face velocities are the mass
// fluxes, so continuity and psi_m (seed Eq. 15) hold to the pressure solve's tolerance.
#include <array>
#include <memory>
#include <vector>

#include "solver/core/state_archive.hpp"
#include "solver/gas/boundary_set.hpp"
#include "solver/gas/convection_scheme.hpp"
#include "solver/gas/gas_fields.hpp"
#include "solver/gas/gas_properties.hpp"
#include "solver/gas/momentum_assembly.hpp"
#include "solver/gas/pressure_solver.hpp"
#include "solver/gas/simple_settings.hpp"
#include "solver/gas/stencil_system.hpp"
#include "solver/gas/step_report.hpp"
#include "solver/gas/thread_chooser.hpp"
#include "solver/grid/structured_grid.hpp"

namespace cfddem::gas {

class GasSolver {
 public:
  // Validates every input (core::InputError naming the field). Starts from eps = 1, plug flow at
  // the inlet velocity and hydrostatic pressure below the outlet.
  GasSolver(const grid::StructuredGrid& grid, const GasProperties& gas, const BoundarySet& boundaries,
            const SimpleSettings& settings, const ConvectionScheme& scheme);

  // eps at both time levels (a start or restart); resets the gas to plug flow in it.
  void initialise_void_fraction(const std::vector<Real>& eps);
  // eps at the new time level of the next step (the previous one is kept for d(eps)/dt).
  void set_void_fraction(const std::vector<Real>& eps);
  // The inlet's superficial velocity from the next step on (a ramped start through
  // fluidisation). Throws core::InputError ("gas.boundary.z_lo.superficial_velocity") unless
  // positive and finite, std::logic_error without an inlet.
  void set_inlet_velocity(Real superficial_velocity);
  // Interphase momentum source, allocated on first use (scenes without particles never pay).
  InterphaseSource& interphase_source();

  // One fluid step of dt: SIMPLE until the normalised residuals are below the tolerance or
  // max_iterations. Throws core::InputError ("gas.time_step") for a dt that is not a time,
  // CourantExceeded when dt breaks the Courant guard and GasDivergence when the iteration blows up.
  StepReport step(Real dt);
  // SIMPLE without the time derivative, up to max_steady_iterations.
  StepReport solve_steady();
  // Steps take the OpenMP threads they are given, or (the default) one thread where that has
  // timed faster (thread_chooser.hpp); a benchmark timing a thread count fixes them.
  void fix_threads(bool fixed) noexcept { thread_choice_.fix(fixed); }
  int thread_switches() const noexcept { return thread_choice_.switches(); }

  const grid::StructuredGrid& grid() const noexcept { return grid_; }
  const GasFields& fields() const noexcept { return fields_; }
  // Velocity at a cell centre (mean of the two faces per axis).
  Vec3 cell_velocity(const Index3& cell) const;
  Real pressure(const Index3& cell) const { return fields_.pressure[grid_.linear(cell)]; }
  // Largest |u| dt / dx over all faces for a step of dt.
  Real courant_number(Real dt) const;

  // Checkpoint (gas_state.cpp): the fields of both time levels, the inlet, the step count and a
  // reused pressure factorisation. load_state takes a state of a solver built from the same scene.
  void save_state(core::StateWriter& out) const;
  void load_state(core::StateReader& in);

 private:
  StepReport iterate(Real inverse_time_step, int max_iterations);  // on the chosen threads, timed
  StepReport simple_iterations(Real inverse_time_step, int max_iterations);
  // Assembles and solves the momentum equations of the three axes, on up to `threads` threads
  // at once (each axis is independent of the others within an iteration).
  void solve_momentum(const MomentumProblem& problem, int threads, StepReport& report, int iteration);
  // U_ref of the normalised residuals (residual_norm.hpp).
  Real imposed_speed() const;
  // The equation (axis, or -1 for continuity) whose source became non-finite, where.
  [[noreturn]] void throw_at_non_finite(const Vector& rhs, long step, int iteration, int axis) const;
  void check_finite(const StepReport& report, int iteration) const;
  void validate_void_fraction(const std::vector<Real>& eps) const;
  void validate_source() const;
  void reset_to_plug_flow();

  grid::StructuredGrid grid_;
  GasProperties gas_;
  BoundarySet boundaries_;
  SimpleSettings settings_;
  ConvectionScheme scheme_;
  GasFields fields_;
  InterphaseSource source_;
  std::array<std::unique_ptr<StencilSystem>, 3> momentum_;
  std::array<Vector, 3> momentum_solution_;
  StencilSystem pressure_system_;
  Vector pressure_correction_;
  std::vector<Real> cell_speed_;  // |u| at the cell centres, the momentum residuals' scale
  PressureSolver pressure_solver_;
  ThreadChooser thread_choice_;
  long step_index_ = 0;
};

}  // namespace cfddem::gas
