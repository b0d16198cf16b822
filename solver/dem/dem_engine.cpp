#include "solver/dem/dem_engine.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "solver/dem/contact_kernel.hpp"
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
  spans_.clear();
  for (long s = 0; s < steps; ++s) {
    if (!list_valid_) {
      rebuild_list(T::history);
      spans_.clear();
    }
    if (spans_.empty()) plan_threads(kRotation);
    compute_forces(tangential, rolling);
    if (integrate<kRotation>(s + 1 == steps)) list_valid_ = false;
    ++steps_;
    time_ = static_cast<Real>(steps_) * settings_.time_step;
  }
}

void Engine::plan_threads(bool rotation) {
  const int threads = std::max(1, std::min(omp_get_max_threads(), static_cast<int>(particles_.size())));
  const long n = static_cast<long>(particles_.size());
  const auto& first = list_.first();
  const auto& partners = list_.partners();
  spans_.resize(static_cast<std::size_t>(threads));
  // Equal work, not equal counts: a particle costs its listed pairs, about three pair-equivalents
  // (walls, integration) and, with contact history, kTouchingCost more for each pair that touched at
  // the last force evaluation; blocks are cut where that running cost reaches t / threads of the total.
  // Timed per thread in the bubbling reference bed (8-8.2 s): about 6 ns per listed pair and 110 ns
  // per touching one. Without the touching term the busier thread had 13.9 s of contact work against
  // 9.4 s; with it 13.1 against 13.1.
  constexpr long kParticleCost = 3, kTouchingCost = 16;
  const auto& touching = pair_history_.touching();
  const bool weigh_touching = touching.size() == partners.size();
  cost_.resize(static_cast<std::size_t>(n) + 1);
  cost_[0] = 0;
  pair_owner_.resize(partners.size());
  for (long i = 0; i < n; ++i) {
    std::fill(pair_owner_.begin() + first[i], pair_owner_.begin() + first[i + 1], static_cast<int>(i));
    long c = first[i + 1] - first[i] + kParticleCost;
    if (weigh_touching)
      for (int k = first[i]; k < first[i + 1]; ++k) c += kTouchingCost * touching[static_cast<std::size_t>(k)];
    cost_[static_cast<std::size_t>(i) + 1] = cost_[static_cast<std::size_t>(i)] + c;
  }
  const long total = cost_[static_cast<std::size_t>(n)];
  int cut = 0;
  for (int t = 0; t < threads; ++t) {
    ThreadSpan& s = spans_[t];
    s.lo = cut;
    const long target = total * (t + 1) / threads;
    while (cut < n && cost_[static_cast<std::size_t>(cut) + 1] <= target) ++cut;
    if (t == threads - 1) cut = static_cast<int>(n);
    s.hi = cut;
    s.reach = s.hi;
    for (int k = first[s.lo]; k < first[s.hi]; ++k) s.reach = std::max(s.reach, partners[k] + 1);
  }
  thread_force_.resize(static_cast<std::size_t>(threads));
  for (auto& b : thread_force_) b.resize(particles_.size());
  if (rotation) {
    thread_torque_.resize(static_cast<std::size_t>(threads));
    for (auto& b : thread_torque_) b.resize(particles_.size());
  }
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
      }
      external_ = std::move(moved);
    }
    old_of_ = order_;
  }
  list_.build(particles_.position, particles_.radius);
  if (history) pair_history_.carry_over(list_, old_of_);
  list_valid_ = true;
}

}  // namespace cfddem::dem
