#pragma once
// Tang, Peters, Kuipers, Kriebitzsch & van der Hoef (2015), AIChE J 61:688, Eq. 21, from immersed-
// boundary simulations of random static arrays (0.1 <= phi <= 0.6, Re <= 1000). With phi = 1 - eps
// and Re = rho eps |u - v| d / mu, in Beetstra's normalisation (beetstra.hpp):
//   F = 10 phi / eps^2 + eps^2 (1 + 1.5 sqrt(phi))
//     + Re (0.11 phi (1 + phi) - 0.00456 / eps^4 + (0.169 eps + 0.0644 / eps^4) Re^-0.343),
// beta = 18 mu eps phi F / d^2, beta/(1 - eps) = 18 (mu/d^2) eps F. Its Stokes-flow part is that of
// van der Hoef et al. (2005), as Beetstra's.
#include <cmath>

#include "solver/drag/slip_state.hpp"

namespace cfddem::drag {

struct Tang {
  static constexpr const char* name = "tang";
  static Real dimensionless(Real eps, Real re) {
    const Real phi = 1.0 - eps;
    const Real eps4 = eps * eps * eps * eps;
    const Real stokes = 10.0 * phi / (eps * eps) + eps * eps * (1.0 + 1.5 * std::sqrt(phi));
    if (!(re > 0.0)) return stokes;
    return stokes + re * (0.11 * phi * (1.0 + phi) - 0.00456 / eps4 + (0.169 * eps + 0.0644 / eps4) * std::pow(re, -0.343));
  }
  Real per_solid(const SlipState& s) const {
    return 18.0 * viscous_scale(s) * s.void_fraction * dimensionless(s.void_fraction, particle_reynolds(s));
  }
};

}  // namespace cfddem::drag
