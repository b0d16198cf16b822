#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>
#include <random>

#include "solver/void_fraction/sphere_box_overlap.hpp"
#include "tests/unit/void_fraction/ball_box_oracle.hpp"

using namespace cfddem::void_fraction;

namespace {
const double kPi = std::acos(-1.0);
}

TEST_CASE("the orthant integral gives the sphere, the hemisphere and every cap", "[void_fraction][exact]") {
  const double r = 0.7725e-3;
  CHECK(8 * orthant_volume(r, 0, 0, 0) == Approx(4.0 / 3.0 * kPi * r * r * r).epsilon(1e-14));
  for (double l : {0.01, 0.2, 0.5, 1.0, 1.5, 1.99}) {
    const double cap = kPi * (l * r) * (l * r) * (r - l * r / 3);  // pi l^2 (r - l/3)
    // z > r - l through the closed-form integral of A(z) with both side planes at 0.
    CHECK(4 * orthant_volume(r, 0, 0, r - l * r) == Approx(cap).epsilon(1e-12));
    CHECK(cap_volume(r, r - l * r) == Approx(cap).epsilon(1e-14));
  }
}

TEST_CASE("the orthant volume matches the seed's segment-area integral", "[void_fraction][exact]") {
  // Seed Table 1: A_BQC(z) = 1/2 (pi/2 - asin(l0/rho) - asin(l1/rho)) rho^2
  //   - 1/2 l0 sqrt(rho^2 - l0^2) - 1/2 l1 sqrt(rho^2 - l1^2) + l0 l1, integrated numerically.
  const double r = 1.0;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 0.8);
  int tested = 0;
  for (int n = 0; n < 200; ++n) {
    const double a = u(rng), b = u(rng), c = u(rng);
    if (a * a + b * b + c * c >= r * r) continue;
    auto area = [&](double z) {
      const double rho2 = r * r - z * z, rho = std::sqrt(rho2);
      if (a * a + b * b >= rho2) return 0.0;
      return 0.5 * (kPi / 2 - std::asin(a / rho) - std::asin(b / rho)) * rho2 - 0.5 * a * std::sqrt(rho2 - a * a) -
             0.5 * b * std::sqrt(rho2 - b * b) + a * b;
    };
    const double top = std::sqrt(r * r - a * a - b * b);
    const double fa = area(c), fm = area(0.5 * (c + top)), fb = area(top);
    const double quad = oracle::simpson(area, c, top, fa, fm, fb, (top - c) / 6 * (fa + 4 * fm + fb), 1e-14, 40);
    CHECK(orthant_volume(r, a, b, c) == Approx(quad).margin(1e-11));
    ++tested;
  }
  CHECK(tested > 100);
}

TEST_CASE("the divergence-theorem quadrant matches its limits and the seed's segment integral", "[void_fraction][exact]") {
  const double r = 0.7725e-3, v = 4.0 / 3.0 * kPi * r * r * r;
  CHECK(quadrant_volume(r, 0, 0) == Approx(v / 4).epsilon(1e-14));
  for (double c : {0.0, 0.1, 0.5, 0.9, 0.999, 0.9999}) {
    // {y > 0, z > c r} is half the cap, pi (r - c)^2 (2 r + c) / 6. The closed form is a sum of
    // terms of order r^3 that cancel for thin pieces: accurate to rounding of the sphere volume
    // (as the orthant integral is), not relative to the piece.
    const double half_cap = kPi * (r - c * r) * (r - c * r) * (2 * r + c * r) / 6;
    CHECK(quadrant_volume(r, 0, c * r) == Approx(half_cap).epsilon(0).margin(1e-15 * v));
    CHECK(quadrant_volume(r, c * r, 0) == Approx(half_cap).epsilon(0).margin(1e-15 * v));
  }
  CHECK(quadrant_volume(r, 0.6 * r, 0.8 * r) == 0);  // b^2 + c^2 = r^2: the planes meet on the sphere
  // Against the area of the disc of radius rho = sqrt(r^2 - z^2) with y > b, rho^2 acos(b / rho)
  // - b sqrt(rho^2 - b^2), integrated over z > c (seed Table 1 with one plane at x = -infinity).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 0.95);
  int tested = 0;
  for (int n = 0; n < 300; ++n) {
    const double b = u(rng) * r, c = u(rng) * r;
    if (b * b + c * c >= r * r) continue;
    auto area = [&](double z) {
      const double rho2 = r * r - z * z;
      if (b * b >= rho2) return 0.0;
      return rho2 * std::acos(b / std::sqrt(rho2)) - b * std::sqrt(rho2 - b * b);
    };
    const double top = std::sqrt(r * r - b * b);
    const double fa = area(c), fm = area(0.5 * (c + top)), fb = area(top);
    const double quad = oracle::simpson(area, c, top, fa, fm, fb, (top - c) / 6 * (fa + 4 * fm + fb), 1e-14 * v, 40);
    CHECK(quadrant_volume(r, b, c) == Approx(quad).epsilon(0).margin(1e-13 * v));
    // Reflections: the rest of the cap beyond z = c.
    CHECK(quadrant_volume(r, -b, c) + quadrant_volume(r, b, c) == Approx(cap_volume(r, c)).epsilon(0).margin(1e-14 * v));
    ++tested;
  }
  CHECK(tested > 150);
}

TEST_CASE("sphere/box volume agrees with an independent quadrature oracle on random boxes", "[void_fraction][exact]") {
  // Oracle accuracy about 1e-12 r^3; the tolerance 1e-10 r^3 is 100x that.
  const double r = 1.3;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.6 * r, 1.6 * r);
  for (int n = 0; n < 400; ++n) {
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      const double p = u(rng), q = u(rng);
      lo[a] = std::min(p, q);
      hi[a] = std::max(p, q);
    }
    const double exact = sphere_box_volume(r, Vec3(lo[0], lo[1], lo[2]), Vec3(hi[0], hi[1], hi[2]));
    INFO(std::setprecision(17) << "box [" << lo[0] << ", " << hi[0] << "] x [" << lo[1] << ", " << hi[1] << "] x [" << lo[2] << ", " << hi[2] << "]");
    CHECK(exact == Approx(oracle::ball_box_volume(r, lo, hi)).margin(1e-10 * r * r * r));
  }
}
