#include "solver/coupling/fluid_forces.hpp"

#include <algorithm>

#include "solver/void_fraction/sphere_box_overlap.hpp"

namespace cfddem::coupling {

namespace {
using void_fraction::sphere_volume;
}  // namespace

void sample_gas(const CouplingSettings& s, const gas::GasProperties& gas, const grid::StructuredGrid& g,
                const GasAtCells& cells, const std::vector<core::Real>& eps, const dem::Particles& particles,
                ParticleGasState& out) {
  interpolation::interpolate(s.interpolation, g, cells.velocity, particles.position, out.gas_velocity);
  interpolation::interpolate(s.interpolation, g, cells.pressure_gradient, particles.position, out.pressure_gradient);
  interpolation::interpolate(s.interpolation, g, eps, particles.position, out.void_fraction);
  const std::size_t n = particles.size();
  out.drag_coefficient.resize(n);
  std::visit(
      [&](const auto& law) {
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
          // Interpolation may overshoot near a packed wall; the drag law needs eps in (0, 1].
          const core::Real e = std::clamp(out.void_fraction[i], core::Real(0.05), core::Real(1));
          out.void_fraction[i] = e;
          const drag::SlipState state{e, (out.gas_velocity[i] - particles.velocity[i]).norm(),
                                      2 * particles.radius[i], gas.density, gas.viscosity};
          out.drag_coefficient[i] = sphere_volume(particles.radius[i]) * law.per_solid(state);
        }
      },
      s.drag_law);
}

void set_fluid_forces(const CouplingSettings& s, const dem::Particles& particles, const ParticleGasState& state,
                      dem::ExternalForces& out) {
  const bool implicit = s.drag_coupling == DragCoupling::semi_implicit;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const core::Vec3 pressure_force =
        s.pressure_gradient_force ? core::Vec3(-sphere_volume(particles.radius[i]) * state.pressure_gradient[i])
                                  : core::Vec3::Zero();
    const core::Real c = state.drag_coefficient[i];
    out.fluid_velocity[i] = state.gas_velocity[i];
    out.drag_coefficient[i] = implicit ? c : 0.0;
    out.explicit_drag[i] = implicit ? core::Vec3::Zero() : core::Vec3(c * (state.gas_velocity[i] - particles.velocity[i]));
    out.explicit_force[i] = implicit ? pressure_force : core::Vec3(pressure_force + out.explicit_drag[i]);
  }
}

}  // namespace cfddem::coupling
