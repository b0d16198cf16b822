#pragma once
// Closed-form volume of a sphere inside axis-aligned regions, the core of the exact
// ("analytical") void fraction of seed Table 1, generalised to any cell size.
// All coordinates are relative to the sphere centre.
#include "solver/core/types.hpp"

namespace cfddem::void_fraction {

using core::Real;
using core::Vec3;

// Volume of the part of a ball of radius r with z > c (a spherical cap for c > 0):
// pi (r - c)^2 (2 r + c) / 3, i.e. pi l^2 (r - l/3) with l = r - c (seed Table 1, scenario B).
Real cap_volume(Real r, Real c) noexcept;

// Volume of the ball of radius r in {y > b, z > c}, for any signs of b and c.
Real quadrant_volume(Real r, Real b, Real c) noexcept;

// Volume of the ball of radius r in the orthant {x > a, y > b, z > c}, any signs.
// For a, b, c >= 0 it integrates the circular-segment area A(z) of seed Table 1
// (A_BQC) from z = c to sqrt(r^2 - a^2 - b^2) in closed form; other signs follow by
// reflection, e.g. V(a<0, b, c) = V_yz(b, c) - V(-a, b, c).
Real orthant_volume(Real r, Real a, Real b, Real c) noexcept;

// Volume of the ball of radius r inside the box [lo, hi] (8-corner inclusion-exclusion
// of orthant_volume). For many cells around one particle use ExactOverlap, which shares
// the corner values between neighbouring cells.
Real sphere_box_volume(Real r, const Vec3& lo, const Vec3& hi) noexcept;

inline Real sphere_volume(Real r) noexcept { return Real(4) / 3 * Real(3.14159265358979323846) * r * r * r; }

}  // namespace cfddem::void_fraction
