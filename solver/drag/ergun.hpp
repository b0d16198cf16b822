#pragma once
// Ergun (1952) as the dense branch of seed Eq. 8:
//   beta = 150 (1 - eps)^2 mu / (eps d^2) + 1.75 (1 - eps) rho |u - v| / d.
// With the force f = V beta/(1 - eps) (u - v) on each particle (solver/README.md section 3) a fixed
// bed gives exactly Ergun's pressure drop, -dp/dz = beta U / eps^2 with U = eps u.
#include "solver/drag/slip_state.hpp"

namespace cfddem::drag {

struct Ergun {
  static constexpr const char* name = "ergun";
  // beta / (1 - eps) [kg/(m3 s)]: the particle's drag coefficient per unit particle volume.
  Real per_solid(const SlipState& s) const {
    const Real solid = 1.0 - s.void_fraction;
    return 150.0 * solid * viscous_scale(s) / s.void_fraction + 1.75 * s.gas_density * s.slip_speed / s.diameter;
  }
};

}  // namespace cfddem::drag
