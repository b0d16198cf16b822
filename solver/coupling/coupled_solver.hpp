#pragma once
// The coupled CFD-DEM step (seed Fig. 1), the only place that sees both phases:
//   1. the gas at the particles (u, eps, grad p of the last fluid step) gives the fluid forces
//      and c = V beta/(1 - eps), beta linearised at the current slip;
//   2. the DEM advances `dem_substeps` steps with them (drag implicit in v, seed Eq. 13);
//   3. the void fraction of the new positions, by the scene's method and clamp;
//   4. the momentum returned with the same fractional volumes, -K u + S;
//   5. one fluid step (SIMPLE) to the new time level.
#include <vector>

#include "solver/coupling/coupling_settings.hpp"
#include "solver/coupling/fluid_forces.hpp"
#include "solver/coupling/gas_at_cells.hpp"
#include "solver/coupling/momentum_exchange.hpp"
#include "solver/dem/dem_engine.hpp"
#include "solver/gas/gas_solver.hpp"
#include "solver/void_fraction/particle_mapper.hpp"

namespace cfddem::coupling {

struct CoupledStepReport {
  core::Real time;            // after the step, s
  gas::StepReport gas;        // SIMPLE iterations, residuals, psi_m
  core::Real min_void_fraction_unclamped;
  core::Real max_void_fraction;
  core::Real clamped_volume;  // solid volume the clamp removed this step, m^3
  std::size_t clamped_cells;
  // Interphase momentum budget of the step (N s): the drag impulse the particles received over the
  // DEM sub-steps, and the impulse of the source handed to the gas, dt (S - K u^{n+1}), all of it
  // and the part its momentum equations took in (the rest lies in the half cells next to walls and
  // the inlet, which the boundary holds: gas::interphase_force). Explicit coupling returns the
  // particles' drag itself, so the first two cancel to round-off; semi-implicit coupling differs
  // by K (u^{n+1} - u^n) and by c (v^N - v) over the sub-steps, the price of its linearisation.
  core::Vec3 drag_impulse_on_particles;
  core::Vec3 drag_impulse_on_gas;
  core::Vec3 drag_impulse_taken_in;
  // |particles + gas| / |particles|; 0 without drag.
  core::Real interphase_imbalance() const;
  // |gas - taken in| / |particles|: the share the boundaries hold.
  core::Real interphase_boundary_share() const;
};

// What the gas solver is built from (the coupling's drag needs the properties too).
struct GasSetup {
  grid::StructuredGrid grid;
  gas::GasProperties properties;
  gas::BoundarySet boundaries;
  gas::SimpleSettings simple;
  gas::ConvectionScheme scheme;
};

// Wall time spent in each part of the coupled steps so far, s.
struct PhaseTimes {
  double dem = 0;            // the DEM sub-steps
  double void_fraction = 0;  // mapping particles to cells and eps
  double gas = 0;            // the SIMPLE step
  double coupling = 0;       // gas at the particles, fluid forces, momentum returned
};

class CoupledSolver {
 public:
  CoupledSolver(dem::Engine engine, const GasSetup& gas, const CouplingSettings& settings, int threads = 0);

  CoupledStepReport step();

  // Checkpoint: time, inlet, the wall times so far, the DEM and the gas. Every other member is
  // recomputed from these at the start of the next step. load_state takes a state saved by a
  // solver built from the same scene and then steps on bit for bit as that solver would have.
  void save_state(core::StateWriter& out) const;
  void load_state(core::StateReader& in);
  // The time, the inlet and the DEM of a saved state, the gas started afresh on them (plug flow
  // through their void fraction): the particles of one grid's run on another grid of the same
  // domain. The gas's first steps are a transient (it settles within tens of steps, its drag
  // relaxation time being about a millisecond); the rest of `in` is left unread.
  void load_particles(core::StateReader& in);
  // The inlet's superficial velocity from the next step on (ramped starts).
  void set_inlet_velocity(core::Real superficial_velocity) {
    gas_solver_.set_inlet_velocity(superficial_velocity);
    inlet_velocity_ = superficial_velocity;
  }
  core::Real inlet_velocity() const noexcept { return inlet_velocity_; }
  const PhaseTimes& phase_times() const noexcept { return times_; }
  // A run that starts from another run's state counts only its own wall time.
  void reset_phase_times() noexcept { times_ = {}; }

  core::Real time() const noexcept { return time_; }
  const dem::Engine& dem() const noexcept { return engine_; }
  const gas::GasSolver& gas() const noexcept { return gas_solver_; }
  // The gas takes exactly the threads it is given (gas::GasSolver::fix_threads), for benchmarks.
  void fix_gas_threads(bool fixed) noexcept { gas_solver_.fix_threads(fixed); }
  const void_fraction::VoidFractionField& void_fraction() const noexcept { return eps_; }
  const CouplingSettings& settings() const noexcept { return settings_; }
  // The drag on particle k (an index into dem().particles()) as the last step returned it to the gas:
  // c (u - v) with c = V beta/(1 - eps) (seed Eqs. 7-9), u the gas and v the particle velocity, N.
  core::Vec3 applied_drag(std::size_t k) const;

 private:
  void map_void_fraction();
  void sample_and_set_forces();
  void return_momentum();
  core::Vec3 particle_drag_impulse() const;

  dem::Engine engine_;
  gas::GasSolver gas_solver_;  // holds Eigen solvers: neither copyable nor movable
  gas::GasProperties gas_;
  CouplingSettings settings_;
  void_fraction::ParticleMapper mapper_;
  void_fraction::CellWeights weights_;
  void_fraction::VoidFractionField eps_;
  GasAtCells cells_;
  ParticleGasState sampled_;
  ExchangeWork exchange_;
  core::Real time_ = 0;
  core::Real inlet_velocity_;
  PhaseTimes times_;
};

}  // namespace cfddem::coupling
