#include "solver/dem/dem_engine.hpp"

#include <algorithm>
#include <cmath>

#include "solver/dem/contact_kernel.hpp"
#include "solver/dem/leapfrog_step.hpp"
#include "solver/dem/contact_material.hpp"
#include "solver/dem/validate_dem_input.hpp"

namespace cfddem::dem {

namespace {
Real largest_radius(const Particles& p) {
  Real r = 0.0;
  for (const Real ri : p.radius) r = std::max(r, ri);
  return r;
}
neighbor::Bounds bounds_of(const BoxWalls& walls) { return {walls.lo, walls.hi}; }
}  // namespace

Engine::Engine(Particles particles, const DemSettings& settings)
    : particles_(std::move(particles)),
      settings_(settings),
      zeta_pp_(0.0),
      zeta_pw_(0.0),
      shortest_collision_time_(validate_dem_input(particles_, settings_)),
      list_(bounds_of(settings.walls), settings.skin, largest_radius(particles_), static_cast<long>(particles_.size())) {
  zeta_pp_ = damping_ratio(settings_.restitution);
  zeta_pw_ = damping_ratio(settings_.wall_restitution);
  switch (settings_.tangential) {
    case TangentialModel::none: tangential_ = NoTangentialForce{}; break;
    case TangentialModel::viscous: tangential_ = ViscousCoulombFriction{}; break;
    case TangentialModel::spring_history:
      tangential_ = CundallStrackFriction{settings_.tangential_stiffness_ratio * settings_.normal_stiffness};
      break;
  }
  if (settings_.rolling_friction > 0.0) rolling_ = ConstantTorqueRolling{settings_.rolling_friction};
  const bool rotation = settings_.tangential != TangentialModel::none || settings_.rolling_friction > 0.0;
  if (rotation) particles_.enable_rotation();
  else particles_.disable_rotation();
  if (settings_.tangential == TangentialModel::spring_history) {
    wall_springs_.assign(3 * particles_.size(), Vec3::Zero());
    wall_touching_.assign(particles_.size(), 0);
  }
  const auto& m = particles_.mass;
  uniform_mass_ = std::all_of(m.begin(), m.end(), [&](Real mi) { return mi == m.front(); });
  uniform_gamma_pp_ = dashpot_coefficient(settings_.normal_stiffness, 0.5 * m.front(), zeta_pp_);
  uniform_gamma_pw_ = dashpot_coefficient(settings_.normal_stiffness, m.front(), zeta_pw_);
  two_zeta_pw_sqrt_k_ = 2.0 * zeta_pw_ * std::sqrt(settings_.normal_stiffness);
}

ExternalForces& Engine::external_forces() {
  if (!external_.enabled()) external_.resize(particles_.size());
  return external_;
}

void Engine::run(long steps) {
  std::visit([&](const auto& tangential, const auto& rolling) { run_typed(steps, tangential, rolling); }, tangential_,
             rolling_);
}

template <class T, class R>
void Engine::run_typed(long steps, const T& tangential, const R& rolling) {
  constexpr bool kRotation = T::active || R::active;
  if (list_valid_ && list_.needs_rebuild(particles_.position)) list_valid_ = false;
  // Particles edited between runs.
  if (near_valid_ && neighbor::moved_beyond(particles_.position, near_positions_, 0.5 * near_skin())) near_valid_ = false;
  threads_.invalidate();
  for (long s = 0; s < steps; ++s) {
    if (!list_valid_) {
      rebuild_list(T::history);
      threads_.invalidate();
    }
    if (threads_.spans().empty()) plan_threads(kRotation);
    compute_forces(tangential, rolling);
    if (integrate<kRotation>(s + 1 == steps)) list_valid_ = false;
    threads_.step_done(list_.first(), list_.partners());
    ++steps_;
    time_ = static_cast<Real>(steps_) * settings_.time_step;
  }
}

void Engine::plan_threads(bool rotation) {
  const int threads = std::max(1, std::min(omp_get_max_threads(), static_cast<int>(particles_.size())));
  threads_.plan(threads, list_.first(), list_.partners(), pair_history_.touching());
  contact_force_.resize(particles_.size());
  if (rotation) contact_torque_.resize(particles_.size());
  deferred_.resize(static_cast<std::size_t>(threads));
}

void Engine::rebuild_list(bool history) {
  const bool sort = settings_.sort_every_builds > 0 && list_.builds() % settings_.sort_every_builds == 0;
  if (history && list_.builds() > 0) pair_history_.save(list_);
  old_of_.clear();
  if (sort) {
    list_.spatial_order(particles_.position, order_);
    particles_.permute(order_);
    if (!wall_springs_.empty()) {
      std::vector<Vec3> moved(wall_springs_.size());
      for (std::size_t k = 0; k < order_.size(); ++k)
        for (int axis = 0; axis < 3; ++axis) moved[3 * k + axis] = wall_springs_[3 * static_cast<std::size_t>(order_[k]) + axis];
      wall_springs_.swap(moved);
      std::vector<std::uint8_t> moved_touching(wall_touching_.size());
      for (std::size_t k = 0; k < order_.size(); ++k) moved_touching[k] = wall_touching_[static_cast<std::size_t>(order_[k])];
      wall_touching_.swap(moved_touching);
    }
    if (external_.enabled()) {
      ExternalForces moved;
      moved.resize(order_.size());
      for (std::size_t k = 0; k < order_.size(); ++k) {
        const auto o = static_cast<std::size_t>(order_[k]);
        moved.explicit_force[k] = external_.explicit_force[o];
        moved.drag_coefficient[k] = external_.drag_coefficient[o];
        moved.fluid_velocity[k] = external_.fluid_velocity[o];
        moved.drag_impulse[k] = external_.drag_impulse[o];
        moved.explicit_drag[k] = external_.explicit_drag[o];
      }
      external_ = std::move(moved);
    }
    old_of_ = order_;
  }
  list_.build(particles_.position, particles_.radius);
  if (history) pair_history_.carry_over(list_, old_of_);
  list_valid_ = true;
  near_valid_ = false;
}

void Engine::collect_near_list() {
  near_pairs_.clear();
  const auto& first = list_.first();
  for (std::size_t t = 0; t < threads_.spans().size(); ++t) {
    const auto from = near_scratch_.begin() + first[static_cast<std::size_t>(threads_.spans()[t].lo)];
    near_pairs_.insert(near_pairs_.end(), from, from + near_built_[t]);
  }
  near_positions_ = particles_.position;
  near_valid_ = true;
  ++near_builds_;
}

std::vector<std::pair<int, int>> Engine::touching_pairs() const {
  std::vector<std::pair<int, int>> out;
  const auto& touching = pair_history_.touching();
  if (touching.size() != list_.pair_count()) return out;
  const auto& first = list_.first();
  const auto& partners = list_.partners();
  for (std::size_t i = 0; i + 1 < first.size(); ++i)
    for (int k = first[i]; k < first[i + 1]; ++k)
      if (touching[static_cast<std::size_t>(k)]) {
        const auto a = particles_.id[i], b = particles_.id[static_cast<std::size_t>(partners[static_cast<std::size_t>(k)])];
        out.emplace_back(std::min(a, b), std::max(a, b));
      }
  return out;
}

}  // namespace cfddem::dem
