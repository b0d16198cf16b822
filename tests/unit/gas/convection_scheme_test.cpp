#include "solver/gas/convection_scheme.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "solver/core/input_error.hpp"

using namespace cfddem::gas;

TEST_CASE("QUICK interpolates a quadratic exactly at the face", "[gas]") {
  // Nodes at -1 (far upwind), 0 (upwind), 1 (downwind); the face is at 1/2 (Leonard 1979).
  for (const auto& c : {std::array<double, 3>{1.0, 0.0, 0.0}, {0.3, -2.0, 0.7}, {-1.5, 0.25, 4.0}}) {
    const auto f = [&](double x) { return c[0] + c[1] * x + c[2] * x * x; };
    CHECK(Quick::face_value(f(0), f(1), f(-1)) == Approx(f(0.5)).margin(1e-14));
  }
}

TEST_CASE("van Leer is central on linear data and upwind at extrema and bounded between neighbours", "[gas]") {
  CHECK(VanLeerTvd::face_value(1.0, 2.0, 0.0) == Approx(1.5));  // r = 1: central
  CHECK(VanLeerTvd::face_value(1.0, 0.0, 0.0) == Approx(1.0));  // r = -inf side: upwind
  CHECK(VanLeerTvd::face_value(2.0, 1.0, 1.0) == Approx(2.0));  // local maximum: upwind
  CHECK(VanLeerTvd::face_value(3.0, 3.0, 1.0) == Approx(3.0));  // flat downstream
  // TVD region (Sweby 1984): for monotone data the face value stays between U and D.
  for (double uu = -3; uu <= 0.99; uu += 0.37)
    for (double d = 1.01; d < 5; d += 0.41) {
      const double f = VanLeerTvd::face_value(1.0, d, uu);
      CHECK(f >= 1.0);
      CHECK(f <= d);
    }
}

TEST_CASE("van Leer stays finite where the slope ratio overflows", "[gas]") {
  // A downwind jump of one ulp against a far-upwind drop of 1e300: r = 1e300 / 2.2e-16 overflows.
  // The limiter tends to 2 (r -> +inf): the face value is the downwind one; to 0 (r -> -inf): upwind.
  const double down = std::nextafter(1.0, 2.0);
  CHECK(VanLeerTvd::face_value(1.0, down, -1e300) == down);
  CHECK(VanLeerTvd::face_value(1.0, down, 1e300) == 1.0);
  CHECK(VanLeerTvd::face_value(-1.0, std::nextafter(-1.0, -2.0), 1e300) == std::nextafter(-1.0, -2.0));
}

TEST_CASE("schemes are chosen by name", "[gas]") {
  CHECK(std::holds_alternative<Quick>(convection_scheme_named("quick")));
  CHECK(std::holds_alternative<VanLeerTvd>(convection_scheme_named("van_leer")));
  CHECK(std::holds_alternative<FirstOrderUpwind>(convection_scheme_named("upwind")));
  CHECK_THROWS_AS(convection_scheme_named("muscl3"), cfddem::core::InputError);
}
