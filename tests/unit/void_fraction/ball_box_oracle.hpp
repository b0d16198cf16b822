#pragma once
// Independent oracle for the volume of a ball inside a box: the outer integral over x by
// adaptive Simpson quadrature (with break points where the integrand has kinks), the
// inner area of a disc inside a rectangle by exact integration of the clipped chord
// length over y. It shares no code with solver/void_fraction. Error target: 1e-12 r^3.
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace oracle {

// Differences of squares are taken as (a - b)(a + b), and the angle by atan2, not asin(y / rho): near the
// rim of the disc (y -> rho) and of the ball (x -> r) the naive forms lose up to half the digits, and
// that noise (1e-10 of the area, more than the tolerance below) kept the adaptive quadrature
// refining until its depth limit, 2^40 evaluations, whenever the compiler rounded them differently
// (fused multiply-adds under -march=native).
inline double chord_primitive(double rho, double y) {  // int sqrt(rho^2 - y^2) dy
  const double s = std::sqrt(std::max((rho - y) * (rho + y), 0.0));
  return 0.5 * (y * s + rho * rho * std::atan2(y, s));
}

// Area of {y^2 + z^2 < rho^2} inside [y0, y1] x [z0, z1].
inline double disc_rectangle_area(double rho, double y0, double y1, double z0, double z1) {
  if (rho <= 0) return 0;
  const double lo = std::max(y0, -rho), hi = std::min(y1, rho);
  if (lo >= hi) return 0;
  std::vector<double> cuts{lo, hi};
  for (double z : {z0, z1})
    if (std::abs(z) < rho) {
      const double y = std::sqrt((rho - z) * (rho + z));
      for (double c : {-y, y})
        if (c > lo && c < hi) cuts.push_back(c);
    }
  std::sort(cuts.begin(), cuts.end());
  double area = 0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1], m = 0.5 * (a + b);
    const double half = std::sqrt((rho - m) * (rho + m));
    const bool top_clipped = z1 < half, bottom_clipped = z0 > -half;
    const double arc = chord_primitive(rho, b) - chord_primitive(rho, a);
    if (z1 <= -half || z0 >= half) continue;
    if (top_clipped && bottom_clipped) area += (z1 - z0) * (b - a);
    else if (top_clipped) area += z1 * (b - a) + arc;
    else if (bottom_clipped) area += arc - z0 * (b - a);
    else area += 2 * arc;
  }
  return area;
}

inline double simpson(const std::function<double(double)>& f, double a, double b, double fa, double fm, double fb,
                      double whole, double tol, int depth) {
  const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
  if (depth <= 0 || std::abs(left + right - whole) <= 15 * tol) return left + right + (left + right - whole) / 15;
  return simpson(f, a, m, fa, flm, fm, left, tol / 2, depth - 1) + simpson(f, m, b, fm, frm, fb, right, tol / 2, depth - 1);
}

// Volume of the ball of radius r centred at the origin inside [lo, hi] (arrays of 3).
inline double ball_box_volume(double r, const double lo[3], const double hi[3]) {
  const double x0 = std::max(lo[0], -r), x1 = std::min(hi[0], r);
  if (x0 >= x1) return 0;
  auto area = [&](double x) { return disc_rectangle_area(std::sqrt(std::max((r - x) * (r + x), 0.0)), lo[1], hi[1], lo[2], hi[2]); };
  // Kinks of the area where the disc radius passes a rectangle side or corner.
  std::vector<double> cuts{x0, x1};
  for (double y : {lo[1], hi[1]})
    for (double z : {0.0, lo[2], hi[2]})
      for (double d2 : {y * y + z * z, y * y, z * z}) {
        if (d2 >= r * r) continue;
        const double x = std::sqrt(r * r - d2);
        for (double c : {-x, x})
          if (c > x0 && c < x1) cuts.push_back(c);
      }
  std::sort(cuts.begin(), cuts.end());
  double v = 0;
  const double tol = 1e-13 * r * r * r;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    if (b - a <= 0) continue;
    const double fa = area(a), fb = area(b), fm = area(0.5 * (a + b));
    v += simpson(area, a, b, fa, fm, fb, (b - a) / 6 * (fa + 4 * fm + fb), tol, 40);
  }
  return v;
}

}  // namespace oracle
