#pragma once
// Planar walls on the six faces of the box, each with its own friction coefficient.
// Face order: x-, x+, y-, y+, z- (floor), z+ (lid).
#include <array>

#include "solver/core/types.hpp"

namespace cfddem::dem {

using core::Real;
using core::Vec3;

struct BoxWalls {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  std::array<Real, 6> friction{0.3, 0.3, 0.3, 0.3, 0.3, 0.3};

  static constexpr int kFaces = 6;
  static constexpr int axis(int face) { return face / 2; }
  static constexpr bool upper(int face) { return face % 2 == 1; }
  // Distance from x to the face, positive inside the box.
  Real gap(int face, const Vec3& x) const { return upper(face) ? hi[axis(face)] - x[axis(face)] : x[axis(face)] - lo[axis(face)]; }
  // Unit vector from a particle towards the face.
  Vec3 outward(int face) const {
    Vec3 n = Vec3::Zero();
    n[axis(face)] = upper(face) ? 1.0 : -1.0;
    return n;
  }
};

}  // namespace cfddem::dem
