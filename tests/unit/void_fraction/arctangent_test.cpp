#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "solver/void_fraction/arctangent.hpp"

using cfddem::void_fraction::detail::arctangent_of_ratio;
using cfddem::void_fraction::detail::kArctangentNodes;

namespace {
// Distance in units of the last place of the reference.
double ulps(double value, double reference) {
  const double ulp = std::nextafter(reference, std::numeric_limits<double>::infinity()) - reference;
  return std::abs(value - reference) / ulp;
}
}  // namespace

TEST_CASE("the arctangent nodes are atan(k/8) rounded", "[void_fraction][exact]") {
  for (int k = 0; k <= 8; ++k) CHECK(ulps(kArctangentNodes[k], std::atan(k / 8.0)) <= 1);
}

TEST_CASE("the inlined arctangent is within 3 ulp of std::atan2 on the quarter plane", "[void_fraction][exact]") {
  CHECK(arctangent_of_ratio(0.0, 1.0) == 0.0);
  CHECK(arctangent_of_ratio(2.0, 2.0) == std::atan(1.0));
  CHECK(arctangent_of_ratio(3.0, 0.0) == Approx(std::atan(1.0) * 2).epsilon(1e-16));
  double worst = 0;
  auto compare = [&](double y, double x) { worst = std::max(worst, ulps(arctangent_of_ratio(y, x), std::atan2(y, x))); };
  // Node boundaries (k/8 +- 1/16 is where the table index changes), their neighbours and
  // their reciprocals, at several scales of the lengths.
  for (double scale : {1e-9, 7.7e-4, 1.0, 3e8}) {
    for (int k = 0; k <= 16; ++k) {
      const double edge = k / 16.0;
      for (double q : {std::nextafter(edge, 0.0), edge, std::nextafter(edge, 2.0)}) {
        compare(q * scale, scale);
        if (q > 0) compare(scale, q * scale);
      }
    }
  }
  // Log-uniform ratios over 1e-300 .. 1e300, and lengths uniform on [0, 2]^2.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> exponent(-150, 150), unit(0, 2);
  for (int n = 0; n < 200000; ++n) {
    compare(std::pow(10.0, exponent(rng)), std::pow(10.0, exponent(rng)));
    const double y = unit(rng), x = unit(rng);
    if (x > 0 || y > 0) compare(y, x);
  }
  CHECK(worst <= 3);
}
