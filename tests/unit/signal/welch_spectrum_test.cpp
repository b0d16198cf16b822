#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "studies/signal/summary.hpp"
#include "studies/signal/welch_spectrum.hpp"

using namespace cfddem::signal;

namespace {
constexpr double kPi = 3.14159265358979323846;

std::vector<double> sine(double amplitude, double f, double fs, std::size_t n, double offset = 0.0,
                         double noise_sd = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_sd > 0 ? noise_sd : 1.0);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = offset + amplitude * std::sin(2 * kPi * f * static_cast<double>(i) / fs + 0.3) +
           (noise_sd > 0 ? noise(rng) : 0.0);
  }
  return x;
}
}  // namespace

TEST_CASE("summary statistics against closed forms", "[signal][summary]") {
  const auto s = summarize({1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  CHECK(s.mean == 5.5);
  CHECK(s.standard_deviation == Approx(std::sqrt(55.0 / 6.0)).epsilon(1e-14));
  CHECK(s.minimum == 1);
  CHECK(s.maximum == 10);
  // A sine over whole periods: mean = offset, SD = A / sqrt(2) (n - 1 divisor).
  const auto x = sine(72.6 * std::sqrt(2.0), 5.0, 1000.0, 2000, 283.0);
  const auto t = summarize(x);
  CHECK(t.mean == Approx(283.0).epsilon(1e-12));
  CHECK(t.standard_deviation == Approx(72.6 * std::sqrt(2000.0 / 1999.0)).epsilon(1e-9));
  // No cancellation for a large mean.
  const auto big = summarize({1e9 + 1, 1e9 + 2, 1e9 + 3});
  CHECK(big.standard_deviation == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("a sine's frequency is recovered to a tenth of a bin, off the bins too", "[signal][welch]") {
  const double fs = 1000.0;
  for (const double f : {3.13, 2.4, 4.87, 1.05}) {
    for (const std::size_t n : {5000u, 4999u, 3001u}) {  // 5 s windows, and uneven lengths
      const auto spectrum = welch_spectrum(sine(50.0, f, fs, n, 500.0), fs);
      INFO("f " << f << " n " << n << " resolution " << spectrum.resolution);
      CHECK(spectrum.segments == 3);
      CHECK(dominant_peak(spectrum).frequency == Approx(f).margin(0.1 * spectrum.resolution));
    }
  }
}

TEST_CASE("Parseval: the density integrates to the variance", "[signal][welch]") {
  const double fs = 500.0;
  const auto x = sine(3.0, 7.3, fs, 10000, 10.0);
  CHECK(total_power(welch_spectrum(x, fs)) == Approx(3.0 * 3.0 / 2.0).epsilon(0.01));
  const auto noisy = sine(3.0, 7.3, fs, 10000, 10.0, 2.0, 7);
  CHECK(total_power(welch_spectrum(noisy, fs)) == Approx(4.5 + 4.0).epsilon(0.03));
}

TEST_CASE("white noise has a flat density sigma^2 / (fs/2)", "[signal][welch]") {
  const double fs = 200.0, sigma = 1.5;
  const auto x = sine(0.0, 1.0, fs, 40000, 0.0, sigma, 3);
  const auto s = welch_spectrum(x, fs, {1000, 0.5});
  CHECK(s.segments == 79);
  double low = 0, high = 0;
  const std::size_t half = s.density.size() / 2;
  for (std::size_t k = 1; k < half; ++k) low += s.density[k];
  for (std::size_t k = half; k + 1 < s.density.size(); ++k) high += s.density[k];
  const double level = sigma * sigma / (fs / 2);
  CHECK(low / static_cast<double>(half - 1) == Approx(level).epsilon(0.03));
  CHECK(high / static_cast<double>(s.density.size() - 1 - half) == Approx(level).epsilon(0.03));
}

TEST_CASE("a noisy bubbling signal still shows its frequency", "[signal][welch]") {
  // Seed Table 3: pressure at 45 mm, mean 283 Pa, SD 72.6 Pa, dominant 3.13 Hz; noise as large as the signal.
  const double fs = 1000.0;
  const auto x = sine(72.6 * std::sqrt(2.0), 3.13, fs, 5000, 283.0, 72.6, 11);
  const auto s = welch_spectrum(x, fs);
  CHECK(dominant_peak(s, 0.5).frequency == Approx(3.13).margin(0.5 * s.resolution));
}

TEST_CASE("bad spectrum requests are rejected", "[signal][welch]") {
  const std::vector<double> x(100, 1.0);
  CHECK_THROWS_AS(welch_spectrum(x, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(welch_spectrum(x, 10.0, {200, 0.5}), std::invalid_argument);
  CHECK_THROWS_AS(welch_spectrum(x, 10.0, {50, 1.0}), std::invalid_argument);
}
