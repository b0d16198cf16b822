#pragma once
// The gas state on the staggered grid: normal velocities on faces (FaceLayout of each axis),
// pressure and void fraction at cell centres, face mass fluxes rho eps_f u A (kg/s).
#include <array>
#include <vector>

#include "solver/core/types.hpp"

namespace cfddem::gas {

using core::Real;

struct GasFields {
  std::array<std::vector<Real>, 3> velocity;              // interstitial velocity u_a on a-faces, m/s
  std::array<std::vector<Real>, 3> velocity_old;          // at the previous time level
  std::array<std::vector<Real>, 3> mass_flux;             // rho eps_f u_a A_a, positive along +a
  std::array<std::vector<Real>, 3> pressure_coefficient;  // SIMPLE d = eps_f A / (a_P / alpha); 0 on fixed faces
  std::vector<Real> pressure;                             // Pa, cell centres
  std::vector<Real> void_fraction;                        // eps at the new time level
  std::vector<Real> void_fraction_old;                    // eps at the previous time level
};

// Momentum returned by the particles, per cell, as an implicit coefficient K (kg m^-3 s^-1)
// and an explicit force density S (N/m3): the gas feels -K u + S. With K = sum beta-terms and
// S = K-weighted particle velocity the coupling makes drag implicit in u (seed Eq. 13).
// Empty vectors mean no particles: nothing is allocated and nothing is added.
struct InterphaseSource {
  std::vector<Real> implicit_coefficient;
  std::array<std::vector<Real>, 3> explicit_force;
  bool active() const noexcept { return !implicit_coefficient.empty(); }
};

}  // namespace cfddem::gas
