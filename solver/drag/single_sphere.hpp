#pragma once
// Drag of one sphere: C_d Re of seed Eq. 9 with its two branches in the corrected order
// (solver/README.md section 3 errata; Schiller & Naumann 1933): C_d = 24/Re (1 + 0.15 Re^0.687) for Re <= 1000,
// 0.44 above. Returned as C_d Re so that it is finite at Re = 0.
#include <cmath>

#include "solver/core/types.hpp"

namespace cfddem::drag {

inline core::Real schiller_naumann_cd_re(core::Real re) {
  return re <= 1000.0 ? 24.0 * (1.0 + 0.15 * std::pow(re, 0.687)) : 0.44 * re;
}

}  // namespace cfddem::drag
