#pragma once
// Closed-form volume of a sphere inside axis-aligned regions, the core of the exact
// ("analytical") void fraction of seed Table 1, generalised to any cell size.
// All coordinates are relative to the sphere centre.
#include <algorithm>
#include <cmath>

#include "solver/core/types.hpp"
#include "solver/void_fraction/arctangent.hpp"

namespace cfddem::void_fraction {

using core::Real;
using core::Vec3;

inline Real sphere_volume(Real r) noexcept { return Real(4) / 3 * Real(3.14159265358979323846) * r * r * r; }

// Volume of the part of a ball of radius r with z > c (a spherical cap for c > 0):
// pi (r - c)^2 (2 r + c) / 3, i.e. pi l^2 (r - l/3) with l = r - c (seed Table 1, scenario B).
inline Real cap_volume(Real r, Real c) noexcept;

// Volume of the ball of radius r in {y > b, z > c}, for any signs of b and c.
inline Real quadrant_volume(Real r, Real b, Real c) noexcept;

// Volume of the ball of radius r in the orthant {x > a, y > b, z > c}, any signs.
// For a, b, c >= 0 it integrates the circular-segment area A(z) of seed Table 1
// (A_BQC) from z = c to sqrt(r^2 - a^2 - b^2) in closed form; other signs follow by
// reflection, e.g. V(a<0, b, c) = V_yz(b, c) - V(-a, b, c).
inline Real orthant_volume(Real r, Real a, Real b, Real c) noexcept;

// Volume of the ball of radius r inside the box [lo, hi] (8-corner inclusion-exclusion
// of orthant_volume). For many cells around one particle use ExactOverlap, which shares
// the corner values between neighbouring cells.
Real sphere_box_volume(Real r, const Vec3& lo, const Vec3& hi) noexcept;


// Definitions inline: the exact method calls these per cell corner in its hot loop.
namespace detail {

constexpr Real kPi = Real(3.14159265358979323846);
// Multiplications by these replace divisions in the hot loop (a division costs ~15 cycles).
constexpr Real kThird = Real(1) / 3, kSixth = Real(1) / 6;

// The terms of the antiderivative of A(z) that belong to one cutting plane at
// distance a >= 0 (a = 0 contributes nothing), given s = sqrt(r^2 - a^2 - z^2). With
// rho^2 = r^2 - z^2 and q^2 = r^2 - a^2 they integrate (a/2) sqrt(rho^2 - a^2) and
// (rho^2/2) asin(a/rho), the latter by parts with
//   int dz / ((r^2 - z^2) sqrt(q^2 - z^2)) = atan(a z / (r sqrt(q^2 - z^2))) / (r a).
// asin(a/rho) = atan(a/s) and asin(z/q) = atan(z/s) stay accurate where the
// arguments approach 1 (asin there loses half the digits); a, z >= 0 here.
inline Real plane_terms(Real r, Real a, Real z, Real s) noexcept {
  if (a <= 0) return 0;
  const Real q2 = r * r - a * a;
  // s = 0 (the top of a piece cut by one plane, z > 0): every angle is pi/2.
  const Real asin_zq = arctangent_of_ratio(z, s);
  const Real asin_arho = arctangent_of_ratio(a, s);
  const Real atan_term = arctangent_of_ratio(a * z, r * s);
  const Real by_parts_rest =
      -a * (3 * r * r + a * a) * kSixth * asin_zq - a * z * kSixth * s + 2 * kThird * r * r * r * atan_term;
  const Real asin_term = Real(0.5) * ((r * r * z - z * z * z * kThird) * asin_arho - by_parts_rest);
  const Real sqrt_term = a / 4 * (z * s + q2 * asin_zq);
  return -asin_term - sqrt_term;
}

// Orthant with a, b, c >= 0: the integral from z = c to top = sqrt(r^2 - a^2 - b^2) of
//   A(z) = rho^2/2 (pi/2 - asin(a/rho) - asin(b/rho)) - a/2 sqrt(rho^2 - a^2) - b/2 sqrt(rho^2 - b^2) + a b
// (seed Table 1, A_BQC). Its antiderivative is pi/4 (r^2 z - z^3/3) + a b z plus the plane terms of a
// and b. The polynomial part is differenced in factored form, (top - c)(pi/4 (r^2 - (top^2 + top c +
// c^2)/3) + a b): subtracting its two values, which agree in most digits for a thin piece, lost up to
// r^3 eps (1.6e-12 of a cap 0.01 r thick, with fused multiply-adds).
inline Real positive_orthant(Real r, Real a, Real b, Real c) noexcept {
  const Real top2 = r * r - a * a - b * b;
  if (top2 <= c * c) return 0;
  const Real top = std::sqrt(top2);
  // At the top of the piece (the edge x = a, y = b meets the sphere) sqrt(rho^2 - a^2) = b exactly.
  const Real sa = a > 0 ? std::sqrt(std::max(top2 - c * c + b * b, Real(0))) : Real(0);
  const Real sb = b > 0 ? std::sqrt(std::max(top2 - c * c + a * a, Real(0))) : Real(0);
  const Real polynomial = (top - c) * (kPi / 4 * (r * r - (top2 + top * c + c * c) * kThird) + a * b);
  const Real planes = plane_terms(r, a, top, b) + plane_terms(r, b, top, a) - plane_terms(r, a, c, sa) - plane_terms(r, b, c, sb);
  return std::max(polynomial + planes, Real(0));
}

// Quadrant with b, c >= 0: the ball in {y > b, z > c} by the divergence theorem,
// V = r^3 Omega / 3 - b F_b / 3 - c F_c / 3, where F_b, F_c are the flat faces (circular
// segments) and Omega the solid angle of the spherical face, from Gauss-Bonnet: two
// small-circle arcs (geodesic curvature h/rho on the unit sphere) meeting twice at the
// interior angle pi/2 - T. With s = sqrt(r^2 - b^2 - c^2), T = atan(b c / (r s)),
// A = acos(c / sqrt(r^2 - b^2)) = atan(s / c) and B = atan(s / b):
//   V = pi r^3 / 3 - 2 r^3 T / 3 - b (3 r^2 - b^2) A / 3 - c (3 r^2 - c^2) B / 3 + 2 b c s / 3.
// Three arctangents and one square root, where 2 positive_orthant(r, 0, b, c) needs two roots.
inline Real positive_quadrant(Real r, Real b, Real c) noexcept {
  const Real s2 = r * r - b * b - c * c;
  if (s2 <= 0) return 0;
  const Real s = std::sqrt(s2);
  const Real t = arctangent_of_ratio(b * c, r * s);
  const Real a_b = arctangent_of_ratio(s, c), a_c = arctangent_of_ratio(s, b);
  const Real v = kThird * (kPi * r * r * r - 2 * r * r * r * t - b * (3 * r * r - b * b) * a_b -
                           c * (3 * r * r - c * c) * a_c + 2 * b * c * s);
  return std::max(v, Real(0));
}

}  // namespace detail

inline Real cap_volume(Real r, Real c) noexcept {
  if (c >= r) return 0;
  if (c <= -r) return sphere_volume(r);
  return detail::kPi * detail::kThird * (r - c) * (r - c) * (2 * r + c);
}

inline Real quadrant_volume(Real r, Real b, Real c) noexcept {
  if (b >= r || c >= r) return 0;
  if (b <= -r) return cap_volume(r, c);
  if (c <= -r) return cap_volume(r, b);
  if (b < 0) return cap_volume(r, c) - quadrant_volume(r, -b, c);
  if (c < 0) return cap_volume(r, b) - quadrant_volume(r, b, -c);
  return detail::positive_quadrant(r, b, c);
}

inline Real orthant_volume(Real r, Real a, Real b, Real c) noexcept {
  if (a >= r || b >= r || c >= r) return 0;
  if (a <= -r) return quadrant_volume(r, b, c);
  if (b <= -r) return quadrant_volume(r, a, c);
  if (c <= -r) return quadrant_volume(r, a, b);
  if (a < 0) return quadrant_volume(r, b, c) - orthant_volume(r, -a, b, c);
  if (b < 0) return quadrant_volume(r, a, c) - orthant_volume(r, a, -b, c);
  if (c < 0) return quadrant_volume(r, a, b) - orthant_volume(r, a, b, -c);
  return detail::positive_orthant(r, a, b, c);
}

}  // namespace cfddem::void_fraction
