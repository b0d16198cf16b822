// Engine::save_state and load_state: the checkpoint of the DEM half of a run.
#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "solver/dem/dem_engine.hpp"

namespace cfddem::dem {

namespace {
void save_particles(const Particles& p, core::StateWriter& out) {
  out.section("dem.particles");
  out.values(p.id);
  out.values(p.position);
  out.values(p.velocity);
  out.values(p.force);
  out.values(p.radius);
  out.values(p.mass);
  out.values(p.inverse_mass);
  out.values(p.angular_velocity);
  out.values(p.torque);
  out.values(p.inverse_inertia);
}

void load_particles(Particles& p, core::StateReader& in) {
  in.section("dem.particles");
  const auto n = static_cast<long>(p.size());
  const long spin = p.rotates() ? n : 0;
  in.values(p.id, "dem particle ids", n);
  in.values(p.position, "dem positions", n);
  in.values(p.velocity, "dem velocities", n);
  in.values(p.force, "dem forces", static_cast<long>(p.force.size()));
  in.values(p.radius, "dem radii", n);
  in.values(p.mass, "dem masses", n);
  in.values(p.inverse_mass, "dem inverse masses", n);
  in.values(p.angular_velocity, "dem angular velocities", spin);
  in.values(p.torque, "dem torques", static_cast<long>(p.torque.size()));
  in.values(p.inverse_inertia, "dem inverse inertias", spin);
}
}  // namespace

void Engine::save_state(core::StateWriter& out) const {
  save_particles(particles_, out);
  out.section("dem.engine");
  out.value(time_);
  out.value(steps_);
  out.value(pair_contacts_);
  out.value(wall_contacts_);
  out.value(static_cast<std::uint8_t>(list_valid_));
  out.value(list_.builds());
  out.values(list_.build_positions());
  out.values(pair_history_.springs());
  out.values(pair_history_.touching());
  out.values(wall_springs_);
  out.values(wall_touching_);
}

void Engine::load_state(core::StateReader& in) {
  load_particles(particles_, in);
  in.section("dem.engine");
  time_ = in.value<Real>();
  steps_ = in.value<long>();
  pair_contacts_ = in.value<long>();
  wall_contacts_ = in.value<long>();
  const bool had_list = in.value<std::uint8_t>() != 0;
  const long builds = in.value<long>();
  std::vector<Vec3> build_positions;
  in.values(build_positions, "dem list build positions");
  const bool history = settings_.tangential == TangentialModel::spring_history;
  in.values(pair_history_.springs(), "dem pair springs");
  in.values(pair_history_.touching(), "dem pair contact flags", static_cast<long>(pair_history_.springs().size()));
  in.values(wall_springs_, "dem wall springs", history ? 3 * static_cast<long>(particles_.size()) : 0);
  in.values(wall_touching_, "dem wall contact flags", history ? static_cast<long>(particles_.size()) : 0);
  list_valid_ = false;
  near_valid_ = false;  // derived from the list and positions; rebuilt by the first step
  if (!build_positions.empty()) {
    if (build_positions.size() != particles_.size())
      throw core::InputError(in.source(), fmt::format("{} list positions", build_positions.size()),
                             fmt::format("do not match the scene's {} particles", particles_.size()));
    list_.restore(build_positions, particles_.radius, builds);
    list_valid_ = had_list;
  }
  if (history && pair_history_.springs().size() != list_.pair_count())
    throw core::InputError(in.source(), fmt::format("{} pair springs", pair_history_.springs().size()),
                           fmt::format("do not match the {} pairs of the restored neighbour list", list_.pair_count()));
}

}  // namespace cfddem::dem
