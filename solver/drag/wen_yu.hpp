#pragma once
// Wen & Yu (1966) as the dilute branch of seed Eq. 8:
//   beta = 0.75 C_d rho eps (1 - eps) |u - v| / d  eps^-2.65,
// with C_d of Eq. 9 (corrected) at Re_p = rho d eps |u - v| / mu. Isolated sphere in creeping
// flow: the force tends to Stokes' 3 pi mu d (u - v).
#include <cmath>

#include "solver/drag/single_sphere.hpp"
#include "solver/drag/slip_state.hpp"

namespace cfddem::drag {

struct WenYu {
  static constexpr const char* name = "wen_yu";
  Real per_solid(const SlipState& s) const {
    const Real cd_re = schiller_naumann_cd_re(particle_reynolds(s));
    return 0.75 * cd_re * viscous_scale(s) * std::pow(s.void_fraction, -2.65);
  }
};

}  // namespace cfddem::drag
