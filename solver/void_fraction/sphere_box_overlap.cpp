#include "solver/void_fraction/sphere_box_overlap.hpp"

#include <algorithm>
#include <cmath>

namespace cfddem::void_fraction {

namespace {

constexpr Real kPi = Real(3.14159265358979323846);

// The terms of the antiderivative of A(z) that belong to one cutting plane at
// distance a >= 0 (a = 0 contributes nothing), given s = sqrt(r^2 - a^2 - z^2). With
// rho^2 = r^2 - z^2 and q^2 = r^2 - a^2 they integrate (a/2) sqrt(rho^2 - a^2) and
// (rho^2/2) asin(a/rho), the latter by parts with
//   int dz / ((r^2 - z^2) sqrt(q^2 - z^2)) = atan(a z / (r sqrt(q^2 - z^2))) / (r a).
// asin(a/rho) = atan2(a, s) and asin(z/q) = atan2(z, s) stay accurate where the
// arguments approach 1 (asin there loses half the digits).
Real plane_terms(Real r, Real a, Real z, Real s) noexcept {
  if (a <= 0) return 0;
  const Real q2 = r * r - a * a;
  const Real asin_zq = std::atan2(z, s);
  const Real asin_arho = std::atan2(a, s);
  const Real by_parts_rest =
      -a * (3 * r * r + a * a) / 6 * asin_zq - a * z / 6 * s + Real(2) / 3 * r * r * r * std::atan2(a * z, r * s);
  const Real asin_term = Real(0.5) * ((r * r * z - z * z * z / 3) * asin_arho - by_parts_rest);
  const Real sqrt_term = a / 4 * (z * s + q2 * asin_zq);
  return -asin_term - sqrt_term;
}

// Antiderivative in z of A(z) = rho^2/2 (pi/2 - asin(a/rho) - asin(b/rho))
//   - a/2 sqrt(rho^2 - a^2) - b/2 sqrt(rho^2 - b^2) + a b   (seed Table 1, A_BQC),
// with sa = sqrt(rho^2 - a^2), sb = sqrt(rho^2 - b^2) given by the caller.
Real segment_area_antiderivative(Real r, Real a, Real b, Real z, Real sa, Real sb) noexcept {
  return kPi / 4 * (r * r * z - z * z * z / 3) + plane_terms(r, a, z, sa) + plane_terms(r, b, z, sb) + a * b * z;
}

// Orthant with a, b, c >= 0.
Real positive_orthant(Real r, Real a, Real b, Real c) noexcept {
  const Real top2 = r * r - a * a - b * b;
  if (top2 <= c * c) return 0;
  const Real top = std::sqrt(top2);
  // At the top of the piece (the edge x = a, y = b meets the sphere) sqrt(rho^2 - a^2) = b exactly.
  const Real sa = std::sqrt(std::max(top2 - c * c + b * b, Real(0)));
  const Real sb = std::sqrt(std::max(top2 - c * c + a * a, Real(0)));
  const Real v = segment_area_antiderivative(r, a, b, top, b, a) - segment_area_antiderivative(r, a, b, c, sa, sb);
  return std::max(v, Real(0));
}

}  // namespace

Real cap_volume(Real r, Real c) noexcept {
  if (c >= r) return 0;
  if (c <= -r) return sphere_volume(r);
  return kPi * (r - c) * (r - c) * (2 * r + c) / 3;
}

Real quadrant_volume(Real r, Real b, Real c) noexcept {
  if (b >= r || c >= r) return 0;
  if (b <= -r) return cap_volume(r, c);
  if (c <= -r) return cap_volume(r, b);
  if (b < 0) return cap_volume(r, c) - quadrant_volume(r, -b, c);
  if (c < 0) return cap_volume(r, b) - quadrant_volume(r, b, -c);
  // {y > b, z > c} is two mirror copies of the orthant with x > 0.
  return 2 * positive_orthant(r, 0, b, c);
}

Real orthant_volume(Real r, Real a, Real b, Real c) noexcept {
  if (a >= r || b >= r || c >= r) return 0;
  if (a <= -r) return quadrant_volume(r, b, c);
  if (b <= -r) return quadrant_volume(r, a, c);
  if (c <= -r) return quadrant_volume(r, a, b);
  if (a < 0) return quadrant_volume(r, b, c) - orthant_volume(r, -a, b, c);
  if (b < 0) return quadrant_volume(r, a, c) - orthant_volume(r, a, -b, c);
  if (c < 0) return quadrant_volume(r, a, b) - orthant_volume(r, a, b, -c);
  return positive_orthant(r, a, b, c);
}

Real sphere_box_volume(Real r, const Vec3& lo, const Vec3& hi) noexcept {
  Real v = 0;
  for (int s = 0; s < 8; ++s) {
    const Real a = (s & 1) ? hi[0] : lo[0];
    const Real b = (s & 2) ? hi[1] : lo[1];
    const Real c = (s & 4) ? hi[2] : lo[2];
    const int upper = ((s & 1) != 0) + ((s & 2) != 0) + ((s & 4) != 0);
    v += (upper % 2 == 0 ? 1 : -1) * orthant_volume(r, a, b, c);
  }
  return std::max(v, Real(0));
}

}  // namespace cfddem::void_fraction
