#pragma once
// Syamlal & O'Brien (1988), Int. J. Multiphase Flow 14:473 (as in the MFiX theory guide, Syamlal,
// Rogers & O'Brien 1993, Eq. 5.8; MFiX's default law):
//   beta = 0.75 eps (1 - eps) rho |u - v| / (V_r^2 d)  C_d(Re / V_r),  C_d = (0.63 + 4.8 sqrt(V_r / Re))^2,
//   V_r  = 0.5 (A - 0.06 Re + sqrt((0.06 Re)^2 + 0.12 Re (2 B - A) + A^2)),
//   A = eps^4.14,  B = c1 eps^1.28 (eps <= 0.85) or eps^d1 (eps > 0.85),  c1 = 0.8, d1 = 2.65,
// with Re = rho d |u - v| / mu, the slip Reynolds number without eps (unlike seed Eq. 8-9).
// V_r is the multi-particle terminal velocity over the single particle's (Garside & Al-Dibouni 1977,
// (V_r - A)/(B - V_r) = 0.06 Re_t), so a homogeneous suspension in equilibrium slips at V_r u_t.
// As beta/(1 - eps) = 0.75 (mu/d^2) eps (C_d Re)(Re/V_r) / V_r; the creeping single sphere feels
// 23.04/24 of Stokes' drag (Dalla Valle's C_d), as published.
#include <cmath>

#include "solver/drag/slip_state.hpp"

namespace cfddem::drag {

struct SyamlalOBrien {
  static constexpr const char* name = "syamlal_obrien";
  static constexpr Real c1 = 0.8, d1 = 2.65;  // MFiX's defaults (drag_c1, drag_d1)

  // Re = rho d |u - v| / mu (Syamlal & O'Brien's definition).
  static Real slip_reynolds(const SlipState& s) {
    return s.gas_density * s.diameter * s.slip_speed / s.gas_viscosity;
  }
  // Dalla Valle (1948): C_d Re = (0.63 sqrt(Re) + 4.8)^2, finite at Re = 0.
  static Real dalla_valle_cd_re(Real re) {
    const Real root = 0.63 * std::sqrt(re) + 4.8;
    return root * root;
  }
  static Real terminal_velocity_ratio(Real eps, Real re) {
    const Real a = std::pow(eps, 4.14);
    const Real b = eps <= 0.85 ? c1 * std::pow(eps, 1.28) : std::pow(eps, d1);
    const Real q = 0.06 * re;
    return 0.5 * (a - q + std::sqrt(q * q + 2.0 * q * (2.0 * b - a) + a * a));
  }
  Real per_solid(const SlipState& s) const {
    const Real re = slip_reynolds(s);
    const Real vr = terminal_velocity_ratio(s.void_fraction, re);
    return 0.75 * viscous_scale(s) * s.void_fraction * dalla_valle_cd_re(re / vr) / vr;
  }
};

}  // namespace cfddem::drag
