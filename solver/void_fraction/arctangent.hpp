#pragma once
// atan(y / x) for y, x >= 0, inlined for the exact method's quadrant, which needs three
// independent arctangents per cut edge: libm's atan is an opaque call (with an accuracy
// check and slow path) that the three cannot overlap through, and neither Eigen 3.4 nor
// the standard library offers a vectorised or inlinable double atan. Accuracy: a few ulp
// (tested against std::atan2 on the quarter plane); the volumes need about 1e-13 of the sphere.
//
// Table-based reduction (as in J.-M. Muller, "Elementary Functions: Algorithms and
// Implementation"): y > x by atan(y/x) = pi/2 - atan(x/y); then q in [0, 1] to the
// nearest node c = k/8 by atan(q) = atan(c) + atan(z), z = (q - c) / (1 + q c), |z| <= 1/16;
// then the odd Taylor series of atan(z) to z^13, whose first omitted term, z^15 / 15, is
// below 2^-59 |z|.
#include <algorithm>

#include "solver/core/types.hpp"

namespace cfddem::void_fraction::detail {

// atan(k / 8), k = 0..8, correctly rounded (tested against std::atan).
inline constexpr core::Real kArctangentNodes[9] = {0.0,
                                                   0.12435499454676144,
                                                   0.24497866312686414,
                                                   0.35877067027057225,
                                                   0.4636476090008061,
                                                   0.5585993153435624,
                                                   0.6435011087932844,
                                                   0.7188299996216245,
                                                   0.7853981633974483};

// atan(y / x) = atan2(y, x) for y, x >= 0, not both zero. Taking the ratio of the smaller
// to the larger saves the reciprocal of x > 1, and z = (n - c d) / (d + c n) needs no
// further division of the ratio.
inline core::Real arctangent_of_ratio(core::Real y, core::Real x) noexcept {
  using core::Real;
  // Branch-free (which of y, x is larger is a coin toss in a bed): min, max and arithmetic selects.
  const Real n = std::min(y, x), d = std::max(y, x);
  const Real swapped = y > x ? Real(1) : Real(0);
  const int k = static_cast<int>(n / d * 8 + Real(0.5));
  const Real c = k * Real(0.125);
  const Real z = (n - c * d) / (d + c * n), w = z * z;
  const Real series =
      z + z * w *
              (Real(-1) / 3 +
               w * (Real(1) / 5 + w * (Real(-1) / 7 + w * (Real(1) / 9 + w * (Real(-1) / 11 + w * (Real(1) / 13))))));
  const Real a = kArctangentNodes[k] + series;
  return swapped * Real(1.5707963267948966) + (1 - 2 * swapped) * a;
}

}  // namespace cfddem::void_fraction::detail
