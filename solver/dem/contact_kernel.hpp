#pragma once
// The contact loop body of Engine, compiled once per (tangential model, rolling model) pair.
// Included by dem_engine.cpp only.
//
// Sign conventions: n is the unit vector from particle i to its partner (particle j, or the wall);
// the overlap rate is (v_i - v_j).n; the normal force on i is -(k_n delta + gamma d(delta)/dt) n
// (no tension cut-off, so the closed-form restitution holds exactly). The contact point lies in the
// middle of the overlap, at arm a_i = r_i - delta/2 from i (a = r - delta on a wall), which keeps the
// total angular momentum of a pair exactly conserved.
#include <omp.h>

#include <cmath>

#include <Eigen/Geometry>

#include "solver/dem/dem_engine.hpp"
#include "solver/dem/normal_force.hpp"

namespace cfddem::dem {

template <class T, class R>
long Engine::pair_forces(int k_begin, int k_end, const T& tangential, const R& rolling, Vec3* __restrict force,
                         Vec3* __restrict torque) {
  constexpr bool kRotation = T::active || R::active;
  // Raw, restrict-qualified views: the force writes cannot alias the inputs.
  const Vec3* __restrict x = particles_.position.data();
  const Vec3* __restrict v = particles_.velocity.data();
  const Real* __restrict r = particles_.radius.data();
  const Real* __restrict m = particles_.mass.data();
  const Vec3* __restrict w = kRotation ? particles_.angular_velocity.data() : nullptr;
  const int* __restrict owner = pair_owner_.data();
  const int* __restrict partners = list_.partners().data();
  Vec3* __restrict springs = pair_history_.springs().data();
  std::uint8_t* __restrict was_touching = pair_history_.touching().data();
  const Real k_n = settings_.normal_stiffness;
  const Real dt = settings_.time_step;
  const Real mu = settings_.friction;
  const Real two_zeta_pp = 2.0 * zeta_pp_;
  const bool uniform = uniform_mass_;
  const Real gamma_uniform = uniform_gamma_pp_;
  long pairs = 0;

  // Three passes over a chunk of listed pairs, each one long loop whatever particles the pairs belong
  // to (a loop per particle ends after a few pairs, at a different count each time, and every such
  // exit mispredicts): find the touching pairs without a data-dependent branch (about half of the
  // list is not touching), take all their distances and inverse distances at once (independent square
  // roots and divisions overlap), then resolve the contacts.
  constexpr int kChunk = 256;
  int touching[kChunk];
  Real distance[kChunk], inverse_distance[kChunk];  // distance holds the squared distance until the second pass
  for (int chunk = k_begin; chunk < k_end; chunk += kChunk) {
    const int chunk_end = std::min(k_end, chunk + kChunk);
    int count = 0;
    for (int k = chunk; k < chunk_end; ++k) {
      const int i = owner[k], j = partners[k];
      const Real reach = r[i] + r[j];
      const Real distance2 = (x[j] - x[i]).squaredNorm();
      const bool is_touching = distance2 < reach * reach;
      touching[count] = k;
      distance[count] = distance2;
      count += is_touching ? 1 : 0;
      if constexpr (T::history) {
        if (is_touching & !was_touching[k]) springs[k].setZero();  // a new contact: history starts afresh
        was_touching[k] = is_touching;
      }
    }
    pairs += count;
    for (int c = 0; c < count; ++c) {
      distance[c] = std::sqrt(distance[c]);
      inverse_distance[c] = 1.0 / distance[c];
    }
    for (int c = 0; c < count; ++c) {
      const int k = touching[c];
      const int i = owner[k], j = partners[k];
      const Vec3 d = x[j] - x[i];
      const Real ri = r[i], rj = r[j];
      const Real dist = distance[c];
      const Vec3 n = d * inverse_distance[c];
      const Real overlap = ri + rj - dist;
      const Real gamma = uniform ? gamma_uniform : two_zeta_pp * std::sqrt(k_n * m[i] * m[j] / (m[i] + m[j]));
      const Vec3 dv = v[i] - v[j];
      const Real overlap_rate = dv.dot(n);
      const Real normal_force = linear_normal_force(k_n, overlap, gamma, overlap_rate);
      Vec3 f = -normal_force * n;
      if constexpr (T::active) {
        const Real arm_i = ri - 0.5 * overlap, arm_j = rj - 0.5 * overlap;
        // The spin part (arm_i w_i + arm_j w_j) x n of the contact-point velocity is tangential already.
        const Vec3 vt = dv - overlap_rate * n + (arm_i * w[i] + arm_j * w[j]).cross(n);
        Vec3 ft;
        if constexpr (T::history) ft = tangential.force(n, vt, normal_force, gamma, mu, dt, springs[k]);
        else ft = tangential.force(vt, normal_force, gamma, mu);
        f += ft;
        const Vec3 moment = n.cross(ft);
        torque[i] += arm_i * moment;
        torque[j] += arm_j * moment;
      }
      if constexpr (R::active) {
        const Vec3 per_radius = rolling.torque_per_radius(w[i] - w[j], normal_force);
        torque[i] += ri * per_radius;
        torque[j] -= rj * per_radius;
      }
      force[i] += f;
      force[j] -= f;
    }
  }
  return pairs;
}

template <class T, class R>
long Engine::wall_forces(int i, const T& tangential, const R& rolling, Vec3* __restrict force, Vec3* __restrict torque) {
  const Real k_n = settings_.normal_stiffness;
  const Real dt = settings_.time_step;
  const Vec3 xi = particles_.position[i], vi = particles_.velocity[i];
  const Real ri = particles_.radius[i];
  Vec3 wi = Vec3::Zero();
  if constexpr (T::active || R::active) wi = particles_.angular_velocity[i];
  Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
  long walls = 0;
  // On each axis only the nearer face can touch (the box is wider than a diameter), so a particle
  // keeps one wall spring per axis.
  const BoxWalls& box = settings_.walls;
  const Real gamma_wall = uniform_mass_ ? uniform_gamma_pw_ : two_zeta_pw_sqrt_k_ * std::sqrt(particles_.mass[i]);
  // The wall contact flags of i, read and written back once (not per axis).
  std::uint8_t walls_touched = T::history ? wall_touching_[i] : 0;
  for (int axis = 0; axis < 3; ++axis) {
    const Real gap_lo = xi[axis] - box.lo[axis], gap_hi = box.hi[axis] - xi[axis];
    const bool upper = gap_hi < gap_lo;
    const Real gap = upper ? gap_hi : gap_lo;
    Vec3* __restrict wall_spring = T::history ? wall_springs_.data() + 3 * static_cast<std::size_t>(i) + axis : nullptr;
    const std::uint8_t wall_bit = static_cast<std::uint8_t>(1u << axis);
    if (gap >= ri) {
      if constexpr (T::history) walls_touched &= static_cast<std::uint8_t>(~wall_bit);
      continue;
    }
    if constexpr (T::history) {
      if (!(walls_touched & wall_bit)) wall_spring->setZero();  // a new contact: history starts afresh
      walls_touched |= wall_bit;
    }
    ++walls;
    Vec3 n = Vec3::Zero();
    n[axis] = upper ? 1.0 : -1.0;
    const Real overlap = ri - gap;
    const Real normal_force = linear_normal_force(k_n, overlap, gamma_wall, vi[axis] * n[axis]);
    Vec3 f = -normal_force * n;
    if constexpr (T::active) {
      const Real arm = ri - overlap;
      Vec3 vt = vi + arm * wi.cross(n);
      vt[axis] = 0.0;  // n is the axis: the tangential part is the other two components
      const Real mu_wall = box.friction[2 * axis + (upper ? 1 : 0)];
      Vec3 ft;
      if constexpr (T::history) ft = tangential.force(n, vt, normal_force, gamma_wall, mu_wall, dt, *wall_spring);
      else ft = tangential.force(vt, normal_force, gamma_wall, mu_wall);
      f += ft;
      ti += arm * n.cross(ft);
    }
    if constexpr (R::active) ti += ri * rolling.torque_per_radius(wi, normal_force);
    fi += f;
  }
  if constexpr (T::history) wall_touching_[i] = walls_touched;
  force[i] += fi;
  if constexpr (T::active || R::active) torque[i] += ti;
  return walls;
}

template <class T, class R>
void Engine::compute_forces(const T& tangential, const R& rolling) {
  constexpr bool kRotation = T::active || R::active;
  long pairs = 0, walls = 0;
  // Half list: a pair is visited once and writes both particles, so every thread accumulates into its
  // own buffer and integrate() sums them: no atomics, no races. Thread t owns particles
  // [lo, hi) and writes only [lo, reach) (its partners lie just above its block after the spatial
  // sort), so it clears only that span and the sum reads the other threads' buffers only there.
  const int threads = static_cast<int>(spans_.size());
#pragma omp parallel num_threads(threads) reduction(+ : pairs, walls)
  for (int t = omp_get_thread_num(); t < threads; t += omp_get_num_threads()) {  // one span per thread
    const ThreadSpan span = spans_[t];
    Vec3* force = thread_force_[t].data();
    Vec3* torque = nullptr;
    if constexpr (kRotation) torque = thread_torque_[t].data();
    std::fill(force + span.lo, force + span.reach, Vec3::Zero());
    if constexpr (kRotation) std::fill(torque + span.lo, torque + span.reach, Vec3::Zero());
    const auto& first = list_.first();
    pairs += pair_forces(first[span.lo], first[span.hi], tangential, rolling, force, torque);
    for (int i = span.lo; i < span.hi; ++i) walls += wall_forces(i, tangential, rolling, force, torque);
  }
  pair_contacts_ = pairs;
  wall_contacts_ = walls;
}

template <bool kRotation>
bool Engine::integrate(bool record) {
  const Real dt = settings_.time_step;
  const Vec3 g = settings_.gravity;
  const bool coupled = external_.enabled();
  const auto& reference = list_.build_positions();
  const int threads = static_cast<int>(spans_.size());
  Particles& p = particles_;
  Real largest2 = 0.0;
#pragma omp parallel num_threads(threads) reduction(max : largest2)
  for (int owner = omp_get_thread_num(); owner < threads; owner += omp_get_num_threads())
  for (int i = spans_[owner].lo; i < spans_[owner].hi; ++i) {
    Vec3 contact = Vec3::Zero(), moment = Vec3::Zero();
    for (int t = 0; t < threads; ++t)
      if (i >= spans_[t].lo && i < spans_[t].reach) {
        contact += thread_force_[t][i];
        if constexpr (kRotation) moment += thread_torque_[t][i];
      }
    if (record) {
      p.force[i] = contact;
      if constexpr (kRotation) p.torque[i] = moment;
    }
    const Vec3 f = contact + p.mass[i] * g;
    if (coupled) {  // seed Eq. 13, implicit in the drag
      const Real c = external_.drag_coefficient[i];
      p.velocity[i] = (p.mass[i] * p.velocity[i] + (f + external_.explicit_force[i] + c * external_.fluid_velocity[i]) * dt) /
                      (p.mass[i] + c * dt);
    } else {
      p.velocity[i] += f * (p.inverse_mass[i] * dt);
    }
    p.position[i] += p.velocity[i] * dt;
    if constexpr (kRotation) p.angular_velocity[i] += moment * (p.inverse_inertia[i] * dt);
    largest2 = std::max(largest2, (p.position[i] - reference[i]).squaredNorm());
  }
  return largest2 > list_.trigger_distance() * list_.trigger_distance();
}

}  // namespace cfddem::dem
