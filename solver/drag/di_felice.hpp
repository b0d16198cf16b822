#pragma once
// Di Felice (1994), Int. J. Multiphase Flow 20:153. Force on a particle
//   f = 0.5 C_d0 rho (pi d^2 / 4) eps^2 |u - v| (u - v) eps^-chi,
//   C_d0 = (0.63 + 4.8 / sqrt(Re))^2,  chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2),
// Re = rho d eps |u - v| / mu. As beta/(1 - eps) = 0.75 (C_d0 Re) (mu/d^2) eps^(1 - chi).
// Its creeping-flow limit is 4.8^2/24 = 0.96 of Stokes' drag, as published.
#include <cmath>

#include "solver/drag/slip_state.hpp"

namespace cfddem::drag {

struct DiFelice {
  static constexpr const char* name = "di_felice";
  static Real exponent(Real re) {
    if (!(re > 0.0)) return 3.7;
    const Real t = 1.5 - std::log10(re);
    return 3.7 - 0.65 * std::exp(-0.5 * t * t);
  }
  Real per_solid(const SlipState& s) const {
    const Real re = particle_reynolds(s);
    const Real root = 0.63 * std::sqrt(re) + 4.8;  // C_d0 Re = (0.63 sqrt(Re) + 4.8)^2
    return 0.75 * root * root * viscous_scale(s) * std::pow(s.void_fraction, 1.0 - exponent(re));
  }
};

}  // namespace cfddem::drag
