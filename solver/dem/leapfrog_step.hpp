#pragma once
// The leapfrog half of Engine's step (dem_engine.hpp): kick-drift of every particle under the contact
// forces of contact_kernel.hpp, gravity and, when the coupling is on, the fluid forces with the drag
// implicit (seed Eq. 13). Included by dem_engine.cpp only.
#include <omp.h>

#include <algorithm>

#include "solver/dem/dem_engine.hpp"

namespace cfddem::dem {

template <bool kRotation>
bool Engine::integrate(bool record) {
  const auto& spans = threads_.spans();
  const int threads = static_cast<int>(spans.size());
  Real largest2 = 0.0, near2 = 0.0;
#pragma omp parallel num_threads(threads) reduction(max : largest2, near2)
  for (int owner = omp_get_thread_num(); owner < threads; owner += omp_get_num_threads()) {
    const ThreadSpan span = spans[owner];
    const Vec3* force = contact_force_.data();
    const Vec3* torque = kRotation ? contact_torque_.data() : nullptr;
    if (record) {
      std::copy(force + span.lo, force + span.hi, particles_.force.begin() + span.lo);
      if constexpr (kRotation) std::copy(torque + span.lo, torque + span.hi, particles_.torque.begin() + span.lo);
    }
    const Moved moved = external_.enabled() ? advance<kRotation, true>(span.lo, span.hi, force, torque)
                                            : advance<kRotation, false>(span.lo, span.hi, force, torque);
    largest2 = std::max(largest2, moved.since_list2);
    near2 = std::max(near2, moved.since_near2);
  }
  const Real near_trigger = 0.5 * near_skin();
  if (near2 > near_trigger * near_trigger) near_valid_ = false;
  return largest2 > list_.trigger_distance() * list_.trigger_distance();
}

template <bool kRotation, bool kCoupled>
Engine::Moved Engine::advance(int lo, int hi, const Vec3* __restrict force, const Vec3* __restrict torque) {
  const Real dt = settings_.time_step;
  const Vec3 g = settings_.gravity;
  Particles& p = particles_;
  Vec3* __restrict x = p.position.data();
  Vec3* __restrict v = p.velocity.data();
  Vec3* __restrict w = kRotation ? p.angular_velocity.data() : nullptr;
  const Real* __restrict m = p.mass.data();
  const Real* __restrict inverse_mass = p.inverse_mass.data();
  const Real* __restrict inverse_inertia = kRotation ? p.inverse_inertia.data() : nullptr;
  const Vec3* __restrict reference = list_.build_positions().data();
  // Before the near list's first build there is nothing to compare with: the list's positions stand in.
  const Vec3* __restrict near_reference = near_positions_.empty() ? reference : near_positions_.data();
  const Vec3* __restrict explicit_force = kCoupled ? external_.explicit_force.data() : nullptr;
  const Real* __restrict drag = kCoupled ? external_.drag_coefficient.data() : nullptr;
  const Vec3* __restrict fluid_velocity = kCoupled ? external_.fluid_velocity.data() : nullptr;
  Vec3* __restrict drag_impulse = kCoupled ? external_.drag_impulse.data() : nullptr;
  Real largest2 = 0.0, near2 = 0.0;
  for (int i = lo; i < hi; ++i) {
    const Vec3 f = force[i] + m[i] * g;
    if constexpr (kCoupled) {  // seed Eq. 13, implicit in the drag
      const Real c = drag[i];
      v[i] = (m[i] * v[i] + (f + explicit_force[i] + c * fluid_velocity[i]) * dt) / (m[i] + c * dt);
      drag_impulse[i] += c * (fluid_velocity[i] - v[i]) * dt;
    } else {
      v[i] += f * (inverse_mass[i] * dt);
    }
    x[i] += v[i] * dt;
    if constexpr (kRotation) w[i] += torque[i] * (inverse_inertia[i] * dt);
    largest2 = std::max(largest2, (x[i] - reference[i]).squaredNorm());
    near2 = std::max(near2, (x[i] - near_reference[i]).squaredNorm());
  }
  return {largest2, near2};
}

}  // namespace cfddem::dem
