#include "solver/simulation/tracked_particle_probe.hpp"

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "solver/dem/contact_query.hpp"
#include "solver/interpolation/cell_gradient.hpp"
#include "solver/probes/viscous_stress.hpp"
#include "solver/void_fraction/sphere_box_overlap.hpp"

namespace cfddem::simulation {

namespace {

core::Index3 holding_cell(const grid::StructuredGrid& g, const core::Vec3& x) {
  return {g.axis_cell(0, x[0]), g.axis_cell(1, x[1]), g.axis_cell(2, x[2])};
}

}  // namespace

TrackedParticleProbe::TrackedParticleProbe(const coupling::CoupledSolver& solver, int index, core::Real viscosity)
    : id_(-1), viscosity_(viscosity) {
  const auto& p = solver.dem().particles();
  if (index < 0 || static_cast<std::size_t>(index) >= p.size()) {
    throw core::InputError("scene.probes.tracked_particle", fmt::format("{}", index),
                           fmt::format("must index the bed's {} particles (0 to {})", p.size(), p.size() - 1));
  }
  id_ = p.id[static_cast<std::size_t>(index)];
}

const std::vector<std::string>& TrackedParticleProbe::columns() {
  static const std::vector<std::string> names{"tracked_drag", "tracked_pressure_gradient", "tracked_viscous_stress",
                                              "tracked_tangential_torque", "tracked_rolling_torque_per_mu"};
  return names;
}

std::vector<double> TrackedParticleProbe::sample(const coupling::CoupledSolver& solver) {
  const auto& engine = solver.dem();
  const auto& p = engine.particles();
  const int k = dem::index_of_id(p, id_);
  const auto ku = static_cast<std::size_t>(k);
  const core::Real r = p.radius[ku];
  const core::Real weight = p.mass[ku] * engine.settings().gravity.norm();
  const core::Real volume = void_fraction::sphere_volume(r);

  const auto& gas = solver.gas();
  const auto& g = gas.grid();
  const core::Index3 cell = holding_cell(g, p.position[ku]);
  core::Vec3 grad_p;
  for (int a = 0; a < 3; ++a) grad_p[a] = interpolation::green_gauss_derivative(g, gas.fields().pressure, cell, a);
  cell_velocity_.resize(g.cell_count());
  for (std::size_t n = 0; n < cell_velocity_.size(); ++n) cell_velocity_[n] = gas.cell_velocity(g.ijk(n));
  const core::Vec3 div_tau = probes::viscous_stress_divergence(g, cell_velocity_, viscosity_, cell);

  const core::Real torque = p.rotates() ? p.torque[ku].norm() : 0.0;
  const core::Vec3 rolling = dem::rolling_torque_per_coefficient(dem::contact_normal_forces(engine, k), r);
  return {solver.applied_drag(ku).norm() / weight, volume * grad_p.norm() / weight,
          volume * div_tau.norm() / weight, torque / (weight * r), rolling.norm() / (weight * r)};
}

}  // namespace cfddem::simulation
