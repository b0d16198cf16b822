#include "solver/dem/particles.hpp"

#include <cmath>

namespace cfddem::dem {

namespace {
constexpr Real kPi = 3.14159265358979323846;

template <class T>
void reorder(std::vector<T>& values, const std::vector<int>& order, std::vector<T>& scratch) {
  if (values.empty()) return;
  scratch.resize(values.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = values[static_cast<std::size_t>(order[k])];
  values.swap(scratch);
}
}  // namespace

void Particles::add(const Vec3& x, const Vec3& v, Real sphere_radius, Real density) {
  const Real m = density * 4.0 / 3.0 * kPi * sphere_radius * sphere_radius * sphere_radius;
  const bool had_rotation = !angular_velocity.empty();
  id.push_back(static_cast<int>(size()));
  position.push_back(x);
  velocity.push_back(v);
  force.push_back(Vec3::Zero());
  radius.push_back(sphere_radius);
  mass.push_back(m);
  inverse_mass.push_back(1.0 / m);
  if (had_rotation) {
    angular_velocity.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    inverse_inertia.push_back(1.0 / (0.4 * m * sphere_radius * sphere_radius));
  }
}

void Particles::enable_rotation() {
  if (!angular_velocity.empty() || size() == 0) return;
  angular_velocity.assign(size(), Vec3::Zero());
  torque.assign(size(), Vec3::Zero());
  inverse_inertia.resize(size());
  for (std::size_t i = 0; i < size(); ++i) inverse_inertia[i] = 1.0 / (0.4 * mass[i] * radius[i] * radius[i]);
}

void Particles::disable_rotation() {
  std::vector<Vec3>().swap(angular_velocity);
  std::vector<Vec3>().swap(torque);
  std::vector<Real>().swap(inverse_inertia);
}

Real Particles::density(std::size_t i) const {
  return mass[i] / (4.0 / 3.0 * kPi * radius[i] * radius[i] * radius[i]);
}

void Particles::permute(const std::vector<int>& order) {
  std::vector<Vec3> v3;
  std::vector<Real> r;
  std::vector<int> ids;
  reorder(id, order, ids);
  reorder(position, order, v3);
  reorder(velocity, order, v3);
  reorder(force, order, v3);
  reorder(angular_velocity, order, v3);
  reorder(torque, order, v3);
  reorder(radius, order, r);
  reorder(mass, order, r);
  reorder(inverse_mass, order, r);
  reorder(inverse_inertia, order, r);
}

Real Particles::kinetic_energy() const {
  Real e = 0.0;
  for (std::size_t i = 0; i < size(); ++i) {
    e += 0.5 * mass[i] * velocity[i].squaredNorm();
    if (!angular_velocity.empty()) e += 0.5 / inverse_inertia[i] * angular_velocity[i].squaredNorm();
  }
  return e;
}

}  // namespace cfddem::dem
