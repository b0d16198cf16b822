#include "solver/dem/contact_material.hpp"

#include <cmath>

namespace cfddem::dem {

namespace {
constexpr Real kPi = 3.14159265358979323846;
}

Real damping_ratio(Real restitution) {
  const Real log_e = std::log(restitution);
  return -log_e / std::sqrt(kPi * kPi + log_e * log_e);
}

Real dashpot_coefficient(Real normal_stiffness, Real effective_mass, Real zeta) {
  return 2.0 * zeta * std::sqrt(normal_stiffness * effective_mass);
}

Real collision_time(Real normal_stiffness, Real effective_mass, Real zeta) {
  return kPi / (std::sqrt(normal_stiffness / effective_mass) * std::sqrt(1.0 - zeta * zeta));
}

Real restitution_of(Real zeta) { return std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta)); }

}  // namespace cfddem::dem
