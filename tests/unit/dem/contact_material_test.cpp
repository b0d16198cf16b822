#include <catch2/catch.hpp>

#include <cmath>

#include "solver/dem/contact_material.hpp"

using namespace cfddem::dem;

TEST_CASE("the damping ratio and the restitution of the linear spring-dashpot are inverse maps") {
  for (const double e : {0.05, 0.3, 0.5, 0.9, 0.99}) CHECK(restitution_of(damping_ratio(e)) == Approx(e).epsilon(1e-12));
  CHECK(damping_ratio(1.0) == 0.0);
  CHECK_FALSE(std::signbit(damping_ratio(1.0)));
  // The reference bed (reports/generated/dem/liggghts/common.in): zeta = 0.033520 for e = 0.9,
  // gamma / m_eff = 2 zeta sqrt(k_n / m_eff) = 6361.9 1/s for a pair of 1.545 mm polystyrene spheres.
  CHECK(damping_ratio(0.9) == Approx(0.033520).epsilon(1e-4));
  const double m = 1150.0 * 4.0 / 3.0 * 3.14159265358979 * std::pow(0.5 * 1.545e-3, 3);
  CHECK(dashpot_coefficient(1e4, 0.5 * m, damping_ratio(0.9)) / (0.5 * m) == Approx(6361.9).epsilon(1e-4));
  CHECK(dashpot_coefficient(1e4, m, damping_ratio(0.9)) / m == Approx(4498.6).epsilon(1e-4));
}

TEST_CASE("an undamped contact lasts half a period of the spring with the effective mass") {
  CHECK(collision_time(100.0, 1.0, 0.0) == Approx(3.14159265358979 / 10.0));
  CHECK(collision_time(100.0, 1.0, 0.6) == Approx(3.14159265358979 / 8.0));
  CHECK(effective_mass(2.0, 2.0) == 1.0);
}
