// Uncertainty of correlated statistics (autocorrelation.hpp, estimate.hpp): quantiles against
// published tables, the correlation time of AR(1) processes against its closed form, and the
// coverage of the 95 % intervals over many seeds.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "studies/signal/autocorrelation.hpp"
#include "studies/signal/estimate.hpp"

using namespace cfddem::signal;

namespace {
// x_t = phi x_{t-1} + e_t, e ~ N(0, 1), started in its stationary law N(0, 1 / (1 - phi^2)):
// mean 0, SD 1 / sqrt(1 - phi^2), tau_int = (1 + phi) / (1 - phi), rho_k = phi^k.
std::vector<double> ar1(double phi, std::size_t n, unsigned seed, double mean = 0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> e(0.0, 1.0);
  std::vector<double> x(n);
  double state = e(rng) / std::sqrt(1 - phi * phi);
  for (auto& v : x) {
    v = mean + state;
    state = phi * state + e(rng);
  }
  return x;
}
}  // namespace

TEST_CASE("quantiles of the normal and Student's t against the tables", "[signal][estimate]") {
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

TEST_CASE("AR(1): autocorrelation phi^k and tau_int (1 + phi) / (1 - phi)", "[signal][estimate]") {
  for (const double phi : {0.0, 0.5, 0.9}) {
    const auto x = ar1(phi, 400000, 7);
    const auto rho = autocorrelation(x, 5);
    INFO("phi = " << phi);
    for (int k = 1; k <= 5; ++k) CHECK(rho[k] == Approx(std::pow(phi, k)).margin(0.01));
    CHECK(integrated_autocorrelation_time(x).tau == Approx((1 + phi) / (1 - phi)).epsilon(0.05));
  }
  // White noise cannot hold more independent samples than it has.
  CHECK(integrated_autocorrelation_time(ar1(0.0, 1000, 3)).tau >= 1.0);
}

TEST_CASE("95 % intervals of the mean and the SD cover the truth 90-98 % of the time", "[signal][estimate][coverage]") {
  constexpr int kSeeds = 400;
  for (const double phi : {0.0, 0.9, 0.98}) {
    const double sd = 1 / std::sqrt(1 - phi * phi);
    int mean_hits = 0, sd_hits = 0;
    double effective = 0;
    for (int seed = 0; seed < kSeeds; ++seed) {
      const auto x = ar1(phi, 4000, 1000 + static_cast<unsigned>(seed), 283.0);
      const Estimate m = mean_with_uncertainty(x);
      const Estimate s = standard_deviation_with_uncertainty(x);
      mean_hits += std::abs(m.value - 283.0) <= m.half_width();
      sd_hits += std::abs(s.value - sd) <= s.half_width();
      effective += m.effective_samples / kSeeds;
    }
    INFO("phi = " << phi << ": mean covered " << mean_hits << ", SD covered " << sd_hits << " of " << kSeeds
                  << ", effective samples " << effective);
    CHECK(mean_hits >= 0.90 * kSeeds);
    CHECK(mean_hits <= 0.98 * kSeeds);
    CHECK(sd_hits >= 0.90 * kSeeds);
    CHECK(sd_hits <= 0.98 * kSeeds);
    CHECK(effective == Approx(4000 * (1 - phi) / (1 + phi)).epsilon(0.15));
  }
}
