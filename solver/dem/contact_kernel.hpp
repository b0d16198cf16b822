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

namespace cfddem::dem {

template <class T, class R>
void Engine::particle_contacts(int i, const T& tangential, const R& rolling, Vec3* __restrict force,
                               Vec3* __restrict torque, long& pair_count, long& wall_count) {
  constexpr bool kRotation = T::active || R::active;
  // Raw, restrict-qualified views: the force writes cannot alias the inputs, so the compiler keeps
  // positions, velocities and constants in registers across the partner loop.
  const Vec3* __restrict x = particles_.position.data();
  const Vec3* __restrict v = particles_.velocity.data();
  const Real* __restrict r = particles_.radius.data();
  const Real* __restrict m = particles_.mass.data();
  const Vec3* __restrict w = kRotation ? particles_.angular_velocity.data() : nullptr;
  const int* __restrict first = list_.first().data();
  const int* __restrict partners = list_.partners().data();
  Vec3* __restrict springs = pair_history_.springs().data();
  const Real k_n = settings_.normal_stiffness;
  const Real dt = settings_.time_step;
  const Real mu = settings_.friction;
  const Real two_zeta_pp = 2.0 * zeta_pp_;
  const Vec3 xi = x[i], vi = v[i];
  const Real ri = r[i], mi = m[i];
  Vec3 wi = Vec3::Zero();
  if constexpr (kRotation) wi = w[i];
  Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
  long pairs = 0, walls = 0;

  for (int k = first[i]; k < first[i + 1]; ++k) {
    const int j = partners[k];
    const Vec3 d = x[j] - xi;
    const Real reach = ri + r[j];
    const Real dist2 = d.squaredNorm();
    if (dist2 >= reach * reach) {
      if constexpr (T::history)
        if (springs[k].squaredNorm() != 0.0) springs[k].setZero();  // contact open: history dropped
      continue;
    }
    ++pairs;
    const Real dist = std::sqrt(dist2);
    const Vec3 n = d * (1.0 / dist);
    const Real overlap = reach - dist;
    const Real gamma = uniform_mass_ ? uniform_gamma_pp_ : two_zeta_pp * std::sqrt(k_n * mi * m[j] / (mi + m[j]));
    const Vec3 dv = vi - v[j];
    const Real normal_force = k_n * overlap + gamma * dv.dot(n);
    Vec3 f = -normal_force * n;
    if constexpr (T::active) {
      const Real arm_i = ri - 0.5 * overlap, arm_j = r[j] - 0.5 * overlap;
      const Vec3& wj = w[j];
      const Vec3 vc = dv + (arm_i * wi + arm_j * wj).cross(n);
      const Vec3 vt = vc - vc.dot(n) * n;
      Vec3 ft;
      if constexpr (T::history) ft = tangential.force(n, vt, normal_force, gamma, mu, dt, springs[k]);
      else ft = tangential.force(vt, normal_force, gamma, mu);
      f += ft;
      const Vec3 moment = n.cross(ft);
      ti += arm_i * moment;
      torque[j] += arm_j * moment;
    }
    if constexpr (R::active) {
      const Vec3 per_radius = rolling.torque_per_radius(wi - w[j], normal_force);
      ti += ri * per_radius;
      torque[j] -= r[j] * per_radius;
    }
    fi += f;
    force[j] -= f;
  }

  // Walls: on each axis only the nearer face can touch (the box is wider than a diameter), so a
  // particle keeps one wall spring per axis.
  const BoxWalls& box = settings_.walls;
  const Real gamma_wall = two_zeta_pw_sqrt_k_ * std::sqrt(mi);
  for (int axis = 0; axis < 3; ++axis) {
    const Real gap_lo = xi[axis] - box.lo[axis], gap_hi = box.hi[axis] - xi[axis];
    const bool upper = gap_hi < gap_lo;
    const Real gap = upper ? gap_hi : gap_lo;
    Vec3* __restrict wall_spring = T::history ? wall_springs_.data() + 3 * static_cast<std::size_t>(i) + axis : nullptr;
    if (gap >= ri) {
      if constexpr (T::history)
        if (wall_spring->squaredNorm() != 0.0) wall_spring->setZero();  // contact open: history dropped
      continue;
    }
    ++walls;
    Vec3 n = Vec3::Zero();
    n[axis] = upper ? 1.0 : -1.0;
    const Real overlap = ri - gap;
    const Real normal_force = k_n * overlap + gamma_wall * vi[axis] * n[axis];
    Vec3 f = -normal_force * n;
    if constexpr (T::active) {
      const Real arm = ri - overlap;
      const Vec3 vc = vi + arm * wi.cross(n);
      const Vec3 vt = vc - vc.dot(n) * n;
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
  force[i] += fi;
  if constexpr (kRotation) torque[i] += ti;
  pair_count += pairs;
  wall_count += walls;
}

template <class T, class R>
void Engine::compute_forces(const T& tangential, const R& rolling) {
  constexpr bool kRotation = T::active || R::active;
  const int n = static_cast<int>(particles_.size());
  long pairs = 0, walls = 0;
  // Half list: a pair is visited once and writes both particles, so every thread accumulates into its
  // own buffer (thread 0 into the particle arrays) and integrate() sums them: no atomics, no races.
#pragma omp parallel reduction(+ : pairs, walls)
  {
    const int t = omp_get_thread_num();
    Vec3* force = t == 0 ? particles_.force.data() : thread_force_[t - 1].data();
    Vec3* torque = nullptr;
    if constexpr (kRotation) torque = t == 0 ? particles_.torque.data() : thread_torque_[t - 1].data();
    std::fill(force, force + n, Vec3::Zero());
    if constexpr (kRotation) std::fill(torque, torque + n, Vec3::Zero());
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) particle_contacts(i, tangential, rolling, force, torque, pairs, walls);
  }
  pair_contacts_ = pairs;
  wall_contacts_ = walls;
}

template <bool kRotation>
bool Engine::integrate() {
  const int n = static_cast<int>(particles_.size());
  const Real dt = settings_.time_step;
  const Vec3 g = settings_.gravity;
  const bool coupled = external_.enabled();
  const auto& reference = list_.build_positions();
  const int extra = static_cast<int>(thread_force_.size());
  Particles& p = particles_;
  Real largest2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest2)
  for (int i = 0; i < n; ++i) {
    for (int t = 0; t < extra; ++t) p.force[i] += thread_force_[t][i];
    const Vec3 f = p.force[i] + p.mass[i] * g;
    if (coupled) {  // seed Eq. 13, implicit in the drag
      const Real c = external_.drag_coefficient[i];
      p.velocity[i] = (p.mass[i] * p.velocity[i] + (f + external_.explicit_force[i] + c * external_.fluid_velocity[i]) * dt) /
                      (p.mass[i] + c * dt);
    } else {
      p.velocity[i] += f * (p.inverse_mass[i] * dt);
    }
    p.position[i] += p.velocity[i] * dt;
    if constexpr (kRotation) {
      for (int t = 0; t < extra; ++t) p.torque[i] += thread_torque_[t][i];
      p.angular_velocity[i] += p.torque[i] * (p.inverse_inertia[i] * dt);
    }
    largest2 = std::max(largest2, (p.position[i] - reference[i]).squaredNorm());
  }
  return largest2 > list_.trigger_distance() * list_.trigger_distance();
}

}  // namespace cfddem::dem
