// MSER-5 (startup.hpp) on series with a known transient: an AR(1) signal (phi = 0.9) plus a start-up
// decay A exp(-t/T) of ten of its SDs. Over many seeds the mean of the truncated series must be
// covered by its 95 % interval 90-98 % of the time, and the whole series' bias, A T / n, must fall to
// what the transient left after each cut d, A sum_{i >= d} exp(-i/T) / (n - d) (MSER minimises the
// mean squared error, not the bias: it cuts at about 2.3 T and keeps a tenth of the bias). The
// transient also widens the whole series' interval, which then covers too, for the wrong reason.
// A stationary series is hardly truncated.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "studies/signal/estimate.hpp"
#include "studies/signal/startup.hpp"

using namespace cfddem::signal;

namespace {
constexpr double kPhi = 0.9;
const double kSd = 1 / std::sqrt(1 - kPhi * kPhi);

TimeSeries with_transient(double amplitude, double decay_samples, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> e(0.0, 1.0);
  TimeSeries s;
  double state = e(rng) * kSd;
  for (std::size_t i = 0; i < n; ++i) {
    s.time.push_back(1e-3 * static_cast<double>(i));
    s.values.push_back(500.0 + state + amplitude * std::exp(-static_cast<double>(i) / decay_samples));
    state = kPhi * state + e(rng);
  }
  return s;
}

std::vector<double> tail(const TimeSeries& s, std::size_t from) {
  return {s.values.begin() + static_cast<long>(from), s.values.end()};
}
}  // namespace

TEST_CASE("MSER-5 truncates a known transient so that the mean's interval covers again", "[signal][startup][coverage]") {
  constexpr int kSeeds = 400;
  constexpr double kDecay = 200;  // samples
  int truncated_hits = 0, whole_hits = 0, all_stationary = 0;
  double mean_cut = 0, truncated_bias = 0, whole_bias = 0, left_bias = 0, spread = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const TimeSeries s = with_transient(10 * kSd, kDecay, 5000, 77 + static_cast<unsigned>(seed));
    const Truncation cut = mser5(s);
    const Estimate truncated = mean_with_uncertainty(tail(s, cut.samples));
    const Estimate whole = mean_with_uncertainty(s.values);
    truncated_hits += std::abs(truncated.value - 500.0) <= truncated.half_width();
    whole_hits += std::abs(whole.value - 500.0) <= whole.half_width();
    all_stationary += cut.stationary;
    mean_cut += static_cast<double>(cut.samples) / kSeeds;
    truncated_bias += (truncated.value - 500.0) / kSeeds;
    spread += truncated.standard_error * truncated.standard_error / kSeeds;
    double left = 0;
    for (std::size_t i = cut.samples; i < s.size(); ++i) left += 10 * kSd * std::exp(-static_cast<double>(i) / kDecay);
    left_bias += left / static_cast<double>(s.size() - cut.samples) / kSeeds;
    whole_bias += (whole.value - 500.0) / kSeeds;
    CHECK(cut.time == s.time[cut.samples]);
  }
  INFO("covered after truncation " << truncated_hits << ", whole series " << whole_hits << " of " << kSeeds
                                   << "; mean truncation " << mean_cut << " samples; bias " << truncated_bias
                                   << " truncated, " << whole_bias << " whole");
  CHECK(truncated_hits >= 0.90 * kSeeds);
  CHECK(truncated_hits <= 0.98 * kSeeds);
  const double transient_bias = 10 * kSd * kDecay / 5000;  // sum of A exp(-i/T) over n, T << n
  CHECK(whole_bias == Approx(transient_bias).epsilon(0.1));
  // Within three Monte Carlo standard errors of the average over seeds.
  CHECK(std::abs(truncated_bias - left_bias) < 3 * std::sqrt(spread / kSeeds));
  CHECK(left_bias < 0.2 * transient_bias);
  CHECK(all_stationary == kSeeds);
  CHECK(mean_cut > 2 * kDecay);
  CHECK(mean_cut < 10 * kDecay);
}

TEST_CASE("MSER-5 hardly truncates a stationary series and flags a drifting one", "[signal][startup]") {
  double mean_cut = 0;
  for (unsigned seed = 0; seed < 100; ++seed) mean_cut += static_cast<double>(mser5(with_transient(0, 1, 5000, seed)).samples) / 100;
  INFO("mean truncation " << mean_cut << " samples of 5000");
  CHECK(mean_cut < 250);
  // A ramp never settles: the minimum sits at the search limit.
  TimeSeries ramp;
  for (int i = 0; i < 1000; ++i) {
    ramp.time.push_back(i * 0.01);
    ramp.values.push_back(i * 0.5);
  }
  CHECK_FALSE(mser5(ramp).stationary);
  CHECK_THROWS(mser5(TimeSeries{{0, 1, 2}, {1, 2, 3}}));
}
