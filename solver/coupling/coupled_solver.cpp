#include "solver/coupling/coupled_solver.hpp"

#include <algorithm>
#include <chrono>

namespace cfddem::coupling {

CoupledSolver::CoupledSolver(dem::Engine engine, const GasSetup& gas, const CouplingSettings& settings, int threads)
    : engine_(std::move(engine)),
      gas_solver_(gas.grid, gas.properties, gas.boundaries, gas.simple, gas.scheme),
      gas_(gas.properties),
      settings_(settings),
      mapper_(threads),
      inlet_velocity_(gas.boundaries.has_inlet() ? gas.boundaries.bottom().superficial_velocity : 0.0) {
  validate(settings_, engine_.settings().time_step);
  map_void_fraction();
  gas_solver_.initialise_void_fraction(eps_.eps);
  engine_.external_forces();  // allocate the coupling's arrays once
}

void CoupledSolver::map_void_fraction() {
  const auto& p = engine_.particles();
  mapper_.map(settings_.void_fraction, gas_solver_.grid(), {p.position, p.radius}, weights_);
  void_fraction::assemble_void_fraction(gas_solver_.grid(), weights_, settings_.clamp, eps_);
}

void CoupledSolver::sample_and_set_forces() {
  const auto& p = engine_.particles();
  gas_at_cells(gas_solver_, cells_);
  sample_gas(settings_, gas_, gas_solver_.grid(), cells_, gas_solver_.fields().void_fraction, p, sampled_);
  auto& ext = engine_.external_forces();
  set_fluid_forces(settings_, p, sampled_, ext);
  std::fill(ext.drag_impulse.begin(), ext.drag_impulse.end(), core::Vec3::Zero());
}

void CoupledSolver::return_momentum() {
  const auto& p = engine_.particles();
  auto& source = gas_solver_.interphase_source();
  if (settings_.drag_coupling == DragCoupling::semi_implicit) {
    // The engine permuted its coupling arrays with the particles, so they match the new order.
    implicit_momentum_exchange(gas_solver_.grid(), weights_, engine_.external_forces().drag_coefficient, p.velocity,
                               exchange_, source);
  } else {
    // Explicit: the drag the particles felt through the sub-steps, frozen at the step's start (the
    // engine reordered it with the particles).
    explicit_momentum_exchange(gas_solver_.grid(), weights_, engine_.external_forces().explicit_drag, exchange_, source);
  }
}

core::Vec3 CoupledSolver::particle_drag_impulse() const {
  core::Vec3 total = core::Vec3::Zero();
  if (settings_.drag_coupling == DragCoupling::semi_implicit) {
    for (const core::Vec3& impulse : engine_.external_forces().drag_impulse) total += impulse;
  } else {
    for (const core::Vec3& drag : engine_.external_forces().explicit_drag) total += drag;
    total *= static_cast<core::Real>(settings_.dem_substeps) * engine_.settings().time_step;
  }
  return total;
}

core::Real CoupledStepReport::interphase_imbalance() const {
  const core::Real scale = drag_impulse_on_particles.norm();
  return scale > 0 ? (drag_impulse_on_particles + drag_impulse_on_gas).norm() / scale : 0.0;
}

core::Real CoupledStepReport::interphase_boundary_share() const {
  const core::Real scale = drag_impulse_on_particles.norm();
  return scale > 0 ? (drag_impulse_on_gas - drag_impulse_taken_in).norm() / scale : 0.0;
}

core::Vec3 CoupledSolver::applied_drag(std::size_t k) const {
  const auto& v = engine_.particles().velocity[k];
  // The same arrays return_momentum() hands to the exchange (both in the particles' current order).
  if (settings_.drag_coupling == DragCoupling::semi_implicit) {
    const auto& ext = engine_.external_forces();
    return ext.drag_coefficient[k] * (ext.fluid_velocity[k] - v);
  }
  return engine_.external_forces().explicit_drag[k];
}

void CoupledSolver::save_state(core::StateWriter& out) const {
  out.section("coupling");
  out.value(time_);
  out.value(inlet_velocity_);
  out.value(times_);
  engine_.save_state(out);
  gas_solver_.save_state(out);
}

void CoupledSolver::load_state(core::StateReader& in) {
  in.section("coupling");
  time_ = in.value<core::Real>();
  inlet_velocity_ = in.value<core::Real>();
  times_ = in.value<PhaseTimes>();
  engine_.load_state(in);
  gas_solver_.load_state(in);
}

void CoupledSolver::load_particles(core::StateReader& in) {
  in.section("coupling");
  time_ = in.value<core::Real>();
  set_inlet_velocity(in.value<core::Real>());
  in.value<PhaseTimes>();  // the other run's wall times
  engine_.load_state(in);
  // The gas as a run would start with these particles (plug flow through their void fraction, no
  // d(eps)/dt): left at the built bed's void fraction, the first step's continuity would see the
  // whole bed move in one step.
  map_void_fraction();
  gas_solver_.initialise_void_fraction(eps_.eps);
}

namespace {
// Runs `work` and adds its wall time to `total`.
template <class Work>
auto timed(double& total, Work&& work) {
  const auto start = std::chrono::steady_clock::now();
  struct Add {
    double& total;
    std::chrono::steady_clock::time_point start;
    ~Add() { total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
  } add{total, start};
  return work();
}
}  // namespace

CoupledStepReport CoupledSolver::step() {
  timed(times_.coupling, [&] { sample_and_set_forces(); });
  timed(times_.dem, [&] { engine_.run(settings_.dem_substeps); });
  timed(times_.void_fraction, [&] {
    map_void_fraction();
    gas_solver_.set_void_fraction(eps_.eps);
  });
  timed(times_.coupling, [&] { return_momentum(); });
  const auto report = timed(times_.gas, [&] { return gas_solver_.step(settings_.fluid_time_step); });
  time_ += settings_.fluid_time_step;
  const core::Real highest = *std::max_element(eps_.eps.begin(), eps_.eps.end());
  return {time_, report, eps_.min_eps_unclamped, highest, eps_.removed_by_clamp, eps_.clamped_cells,
          particle_drag_impulse(), settings_.fluid_time_step * report.interphase_force,
          settings_.fluid_time_step * report.interphase_force_taken_in};
}

}  // namespace cfddem::coupling
