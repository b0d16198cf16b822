#pragma once
// What every drag law needs: the local state of the gas around one particle.
#include "solver/core/types.hpp"

namespace cfddem::drag {

using core::Real;

struct SlipState {
  Real void_fraction;  // eps at the particle (0, 1]
  Real slip_speed;     // |u_g - v_p|, interstitial gas velocity relative to the particle [m/s]
  Real diameter;       // d_p [m]
  Real gas_density;    // rho_g [kg/m3]
  Real gas_viscosity;  // mu_g [Pa s]
};

// Particle Reynolds number as in seed Eq. 8-9 (solver/README.md section 3): rho_g d_p eps |u - v| / mu_g.
inline Real particle_reynolds(const SlipState& s) {
  return s.gas_density * s.diameter * s.void_fraction * s.slip_speed / s.gas_viscosity;
}

// rho_g eps |u - v| / d_p written as Re mu / d^2, so that laws stay finite at zero slip.
inline Real viscous_scale(const SlipState& s) { return s.gas_viscosity / (s.diameter * s.diameter); }

}  // namespace cfddem::drag
