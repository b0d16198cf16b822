#pragma once
// Beetstra, van der Hoef & Kuipers (2007), AIChE J 53:489, from lattice-Boltzmann
// simulations of monodisperse arrays. Dimensionless drag (Stokes drag at the superficial slip)
//   F = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi))
//     + 0.413 Re / (24 eps^2) (1/eps + 3 eps phi + 8.4 Re^-0.343) / (1 + 10^(3 phi) Re^-(1 + 4 phi)/2),
// phi = 1 - eps, Re = rho eps |u - v| d / mu, and beta = 18 mu eps phi F / d^2, so
// beta/(1 - eps) = 18 (mu/d^2) eps F; an isolated sphere in creeping flow feels Stokes' drag.
#include <cmath>

#include "solver/drag/slip_state.hpp"

namespace cfddem::drag {

struct Beetstra {
  static constexpr const char* name = "beetstra";
  static Real dimensionless(Real eps, Real re) {
    const Real phi = 1.0 - eps;
    const Real low_re = 10.0 * phi / (eps * eps) + eps * eps * (1.0 + 1.5 * std::sqrt(phi));
    if (!(re > 0.0)) return low_re;
    const Real inertial = 0.413 * re / (24.0 * eps * eps) * (1.0 / eps + 3.0 * eps * phi + 8.4 * std::pow(re, -0.343)) /
                          (1.0 + std::pow(10.0, 3.0 * phi) * std::pow(re, -0.5 * (1.0 + 4.0 * phi)));
    return low_re + inertial;
  }
  Real per_solid(const SlipState& s) const {
    return 18.0 * viscous_scale(s) * s.void_fraction * dimensionless(s.void_fraction, particle_reynolds(s));
  }
};

}  // namespace cfddem::drag
