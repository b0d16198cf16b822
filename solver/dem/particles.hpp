#pragma once
// Particle state as structure of arrays: one contiguous array per quantity, indexed by particle.
// A 3-vector quantity is stored as one Vec3 per particle because the contact loop reads x, v (and
// omega) of a partner together: one cache line per partner instead of three. Arrays of physics a
// scene turns off (angular velocity, torque, inertia when nothing rotates) stay empty.
#include <vector>

#include "solver/core/types.hpp"

namespace cfddem::dem {

using core::Real;
using core::Vec3;

struct Particles {
  std::vector<int> id;  // stable identity; the engine reorders particles for locality
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> force;  // contact force of the last step of the last Engine::run (not updated in between)
  std::vector<Real> radius;
  std::vector<Real> mass;
  std::vector<Real> inverse_mass;
  // Rotation (allocated by enable_rotation only).
  std::vector<Vec3> angular_velocity;
  std::vector<Vec3> torque;  // contact torque, likewise
  std::vector<Real> inverse_inertia;  // solid sphere: I = 2/5 m r^2

  std::size_t size() const noexcept { return position.size(); }
  bool rotates() const noexcept { return !angular_velocity.empty(); }

  // Adds a solid sphere of the given density (kg/m3) at rest in rotation.
  void add(const Vec3& x, const Vec3& v, Real sphere_radius, Real density);
  void enable_rotation();
  void disable_rotation();
  Real density(std::size_t i) const;

  // Reorders every allocated array: new particle k is old particle order[k].
  void permute(const std::vector<int>& order);

  Real kinetic_energy() const;  // translational plus rotational
};

}  // namespace cfddem::dem
