// Uncertainty of correlated statistics (autocorrelation.hpp, estimate.hpp): the correlation time
// of AR(1) processes against its closed form, and the coverage of the 95 % intervals over many seeds.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "studies/signal/autocorrelation.hpp"
#include "studies/signal/estimate.hpp"
#include "tests/unit/signal/ar1_signal.hpp"

using namespace cfddem::signal;

using cfddem::test::ar1;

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

TEST_CASE("a quasi-periodic AR(2), as a bubbling bed's pressure: tau_int conservative, never low", "[signal][estimate][coverage]") {
  // x_t = a1 x_{t-1} + a2 x_{t-2} + e_t with roots r exp(+-i theta): period 100 samples, decay 200.
  // Long-run variance sigma_e^2 / (1 - a1 - a2)^2 over var(x) gives tau_int in closed form (5.04).
  // The autocorrelation's negative lobes are what make it small; the window stops inside the
  // oscillation and reads about 1.9x high (documented in autocorrelation.hpp), so the intervals
  // cover more than 95 % but must never cover less.
  const double r = 0.995, theta = 2 * 3.14159265358979323846 / 100, a1 = 2 * r * std::cos(theta), a2 = -r * r;
  const double tau = (1 + a2) * ((1 - a2) * (1 - a2) - a1 * a1) / ((1 - a2) * (1 - a1 - a2) * (1 - a1 - a2));
  CHECK(tau == Approx(5.04).margin(0.01));
  constexpr int kSeeds = 300;
  int hits = 0;
  double estimated = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    std::mt19937_64 rng(11 + static_cast<unsigned>(seed));
    std::normal_distribution<double> e(0.0, 1.0);
    double x1 = 0, x2 = 0;
    std::vector<double> x;
    for (int i = -3000; i < 4000; ++i) {  // 3000 samples of burn-in: r^3000 ~ 3e-7
      const double v = a1 * x1 + a2 * x2 + e(rng);
      x2 = x1;
      x1 = v;
      if (i >= 0) x.push_back(v);
    }
    const Estimate m = mean_with_uncertainty(x);
    hits += std::abs(m.value) <= m.half_width();
    estimated += integrated_autocorrelation_time(x).tau / kSeeds;
  }
  INFO("covered " << hits << " of " << kSeeds << ", tau_int " << estimated << " against " << tau);
  CHECK(hits >= 0.95 * kSeeds);
  CHECK(estimated >= tau);
  CHECK(estimated <= 2.5 * tau);
}
