#include "solver/dem/contact_material.hpp"

#include <cmath>

namespace cfddem::dem {

namespace {
constexpr Real kPi = 3.14159265358979323846;
}

Real damping_ratio(Real restitution) {
  const Real log_e = std::log(restitution);
  if (log_e == 0.0) return 0.0;  // +0, not -0 (-log 1 is -0, and atan2 tells the two apart)
  return -log_e / std::sqrt(kPi * kPi + log_e * log_e);
}

Real dashpot_coefficient(Real normal_stiffness, Real effective_mass, Real zeta) {
  return 2.0 * zeta * std::sqrt(normal_stiffness * effective_mass);
}

Real collision_time(Real normal_stiffness, Real effective_mass, Real zeta) {
  return kPi / (std::sqrt(normal_stiffness / effective_mass) * std::sqrt(1.0 - zeta * zeta));
}

Real restitution_of(Real zeta) { return std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta)); }

namespace {
// omega t at which the clipped force first vanishes (contact_material.hpp); pi without damping.
Real clipped_phase(Real zeta) {
  const Real root = std::sqrt(1.0 - zeta * zeta);
  return std::atan2(2.0 * zeta * root, 2.0 * zeta * zeta - 1.0);
}
}  // namespace

Real clipped_restitution(Real zeta) { return std::exp(-zeta * clipped_phase(zeta) / std::sqrt(1.0 - zeta * zeta)); }

Real clipped_contact_duration(Real normal_stiffness, Real effective_mass, Real zeta) {
  const Real omega0 = std::sqrt(normal_stiffness / effective_mass);
  return clipped_phase(zeta) / (omega0 * std::sqrt(1.0 - zeta * zeta)) + 2.0 * zeta / omega0;
}

}  // namespace cfddem::dem
