#pragma once
// Gidaspow (1994), seed Eq. 8: Ergun for eps <= 0.8, Wen-Yu above. The switch is
// discontinuous, as published; the seed's default law.
#include "solver/drag/ergun.hpp"
#include "solver/drag/wen_yu.hpp"

namespace cfddem::drag {

struct Gidaspow {
  static constexpr const char* name = "gidaspow";
  static constexpr Real switch_void_fraction = 0.8;
  Real per_solid(const SlipState& s) const {
    return s.void_fraction <= switch_void_fraction ? Ergun{}.per_solid(s) : WenYu{}.per_solid(s);
  }
};

}  // namespace cfddem::drag
