#pragma once
// Hill, Koch & Ladd (2001), J. Fluid Mech. 448:213 and 448:243, from lattice-Boltzmann simulations
// of ordered and random arrays, in the form blended over all eps and Re by Benyahia, Syamlal &
// O'Brien (2006), Powder Technol. 162:166 (MFiX's KOCH_HILL). With phi = 1 - eps and
// Re = rho eps |u - v| d / (2 mu) (half the particle Reynolds number of seed Eq. 8):
//   F = 1 + 3/8 Re                   phi <= 0.01 and Re <= Re_1 = (F_2 - 1)/(3/8 - F_3)  (Oseen)
//   F = F_0 + F_1 Re^2               phi >  0.01 and Re <= Re_2, the larger root of F_0 + F_1 Re^2 = F_2 + F_3 Re
//   F = F_2 + F_3 Re                 otherwise,
// where F_0 and F_2 blend the dilute fits into Carman-Kozeny's 10 phi / eps^3 with the weight
// w = exp(-10 (0.4 - phi)/phi), and F_1, F_3 are the inertial fits. F normalises the total force
// (the mean pressure gradient's part included), so beta = 18 mu eps^2 phi F / d^2 and
// beta/(1 - eps) = 18 (mu/d^2) eps^2 F: Stokes' drag for one sphere, Carman-Kozeny for phi >= 0.4.
#include <algorithm>
#include <cmath>

#include "solver/drag/slip_state.hpp"

namespace cfddem::drag {

struct KochHill {
  static constexpr const char* name = "koch_hill";

  struct Fits {
    Real f0, f1, f2, f3;
  };
  static Real carman_kozeny(Real phi) { return 10.0 * phi / std::pow(1.0 - phi, 3); }
  static Fits fits(Real phi) {
    // Both vanish as phi -> 0; written so that phi = 0 divides by nothing.
    const Real w = phi > 0.0 ? std::exp(-10.0 * (0.4 - phi) / phi) : 0.0;
    const Real phi_log_phi = phi > 0.0 ? phi * std::log(phi) : 0.0;
    const Real dilute_head = 1.0 + 3.0 * std::sqrt(0.5 * phi) + 135.0 / 64.0 * phi_log_phi;
    Fits f{};
    f.f0 = phi < 0.4 ? (1.0 - w) * (dilute_head + 17.14 * phi) /
                               (1.0 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi) +
                           w * carman_kozeny(phi)
                     : carman_kozeny(phi);
    f.f1 = phi <= 0.1 ? std::sqrt(2.0 / std::max(phi, Real(0.01))) / 40.0  // only phi > 0.01 uses F_1
                       : 0.11 + 5.1e-4 * std::exp(11.6 * phi);
    f.f2 = phi < 0.4 ? (1.0 - w) * (dilute_head + 17.89 * phi) /
                               (1.0 + 0.681 * phi - 11.03 * phi * phi + 15.41 * phi * phi * phi) +
                           w * carman_kozeny(phi)
                     : carman_kozeny(phi);
    f.f3 = phi < 0.0953 ? 0.9351 * phi + 0.03667 : 0.0673 + 0.212 * phi + 0.0232 / std::pow(1.0 - phi, 5);
    return f;
  }
  // The dilute (Oseen) branch ends where it meets the inertial fit.
  static Real dilute_transition(const Fits& f) { return (f.f2 - 1.0) / (3.0 / 8.0 - f.f3); }
  static Real dense_transition(const Fits& f) {
    return (f.f3 + std::sqrt(f.f3 * f.f3 - 4.0 * f.f1 * (f.f0 - f.f2))) / (2.0 * f.f1);
  }
  static Real dimensionless(Real eps, Real re_half) {
    const Real phi = 1.0 - eps;
    const Fits f = fits(phi);
    if (phi <= 0.01) return re_half <= dilute_transition(f) ? 1.0 + 3.0 / 8.0 * re_half : f.f2 + f.f3 * re_half;
    return re_half <= dense_transition(f) ? f.f0 + f.f1 * re_half * re_half : f.f2 + f.f3 * re_half;
  }
  Real per_solid(const SlipState& s) const {
    const Real eps = s.void_fraction;
    return 18.0 * viscous_scale(s) * eps * eps * dimensionless(eps, 0.5 * particle_reynolds(s));
  }
};

}  // namespace cfddem::drag
