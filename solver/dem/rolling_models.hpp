#pragma once
// Rolling resistance, one small type per model (see tangential_models.hpp for the pattern).
#include <cmath>

#include "solver/core/types.hpp"

namespace cfddem::dem {

using core::Real;
using core::Vec3;

struct NoRollingResistance {
  static constexpr bool active = false;
};

// Directional constant torque (seed Appendix B, Eq. B1): T_r,i = -mu_r F_n r_i w_ij / |w_ij|
// with w_ij = w_i - w_j; the partner gets +mu_r F_n r_j w_ij / |w_ij|.
// F_n is the compressive normal force, >= 0 (normal_force.hpp).
// Returns the unit direction times mu_r F_n (zero when the pair does not roll relative to itself).
struct ConstantTorqueRolling {
  static constexpr bool active = true;
  Real coefficient;  // mu_r

  Vec3 torque_per_radius(const Vec3& relative_spin, Real normal_force) const {
    const Real spin = relative_spin.norm();
    if (spin <= 0.0) return Vec3::Zero();
    return (-coefficient * normal_force / spin) * relative_spin;
  }
};

}  // namespace cfddem::dem
