// The normal and Student's t quantiles (quantiles.hpp) against published tables.
#include <catch2/catch.hpp>

#include <utility>

#include "solver/core/quantiles.hpp"

using namespace cfddem::core;

TEST_CASE("quantiles of the normal and Student's t against the tables", "[core][quantiles]") {
  CHECK(normal_quantile(0.975) == Approx(1.959963984540054).epsilon(1e-12));
  CHECK(normal_quantile(0.995) == Approx(2.575829303548901).epsilon(1e-12));
  CHECK(normal_quantile(0.01) == Approx(-2.326347874040841).epsilon(1e-12));
  // t_{0.975, nu}, Abramowitz & Stegun Table 26.10.
  const std::pair<double, double> table[] = {{1, 12.706}, {2, 4.303}, {3, 3.182}, {4, 2.776}, {5, 2.571},
                                             {10, 2.228}, {20, 2.086}, {30, 2.042}, {120, 1.980}};
  for (const auto& [nu, t] : table) {
    INFO("nu = " << nu);
    CHECK(student_t_quantile(0.975, nu) == Approx(t).epsilon(2e-3));
  }
  CHECK(student_t_quantile(0.995, 10) == Approx(3.169).epsilon(2e-3));
}

