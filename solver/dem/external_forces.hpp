#pragma once
// The hook through which the coupling acts on particles (drag, pressure gradient): per particle an
// explicit force and an implicit drag coefficient c (kg/s) towards a fluid velocity u, so that the
// velocity update is the seed's Eq. 13,
//   m (v^{n+1} - v^n) = (F_explicit + c (u - v^{n+1}) + f_c + m g) dt,
// solved for v^{n+1} = (m v^n + (F_explicit + c u + f_c + m g) dt) / (m + c dt).
// With c = V beta / (1 - eps) from the previous fluid step this is the semi-implicit drag.
// The engine adds up what the implicit drag gave each particle, drag_impulse += c (u - v^{n+1}) dt
// per step, so the coupling can return exactly that to the gas (or measure what it returns); the
// coupling zeroes it. explicit_drag records the drag part of explicit_force (explicit coupling),
// which the engine does not read but keeps in the particles' order. The arrays are allocated only
// when a scene enables the hook.
#include <vector>

#include "solver/core/types.hpp"

namespace cfddem::dem {

struct ExternalForces {
  std::vector<core::Vec3> explicit_force;
  std::vector<core::Real> drag_coefficient;
  std::vector<core::Vec3> fluid_velocity;
  std::vector<core::Vec3> drag_impulse;  // N s, since the coupling last zeroed it
  std::vector<core::Vec3> explicit_drag;  // N, included in explicit_force

  bool enabled() const noexcept { return !explicit_force.empty(); }
  void resize(std::size_t n) {
    explicit_force.assign(n, core::Vec3::Zero());
    drag_coefficient.assign(n, 0.0);
    fluid_velocity.assign(n, core::Vec3::Zero());
    drag_impulse.assign(n, core::Vec3::Zero());
    explicit_drag.assign(n, core::Vec3::Zero());
  }
};

}  // namespace cfddem::dem
