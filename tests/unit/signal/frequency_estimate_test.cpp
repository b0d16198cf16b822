// The dominant frequency with its uncertainty (frequency_estimate.hpp) on noisy quasi-periodic
// signals of known frequency: a sine whose phase diffuses (a Lorentzian line of known centre, as a
// bubbling bed's pressure shows) plus white noise. Over many seeds the nominal 95 % interval must
// cover the centre 90-98 % of the time.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "studies/signal/frequency_estimate.hpp"

using namespace cfddem::signal;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Phase random walk of variance 2 pi linewidth / fs per sample: a line of half-width `linewidth` Hz.
std::vector<double> bubbling(double f0, double linewidth, double fs, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> e(0.0, 1.0);
  std::uniform_real_distribution<double> start(0.0, 2 * kPi);
  std::vector<double> x(n);
  double phase = start(rng);
  const double step = std::sqrt(2 * kPi * linewidth / fs);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = 500 + 80 * std::sin(2 * kPi * f0 * static_cast<double>(i) / fs + phase) + 30 * e(rng);
    phase += step * e(rng);
  }
  return x;
}
}  // namespace

TEST_CASE("a clean sine's frequency is found off the bins, with a tiny interval", "[signal][frequency]") {
  const auto x = bubbling(2.37, 0.0, 1000, 5000, 1);
  const FrequencyEstimate f = dominant_frequency_with_uncertainty(x, 1000, 4, 0.5);
  CHECK(f.resolution == Approx(0.8));
  CHECK(f.segment_peaks.size() == 4);
  CHECK(f.frequency.value == Approx(2.37).margin(0.05 * f.resolution));
  CHECK(f.frequency.standard_error < 0.05 * f.resolution);
}

TEST_CASE("95 % intervals of the dominant frequency cover the line's centre 90-98 % of the time", "[signal][frequency][coverage]") {
  constexpr int kSeeds = 400;
  for (const double f0 : {2.1, 2.5, 3.13}) {
    int hits = 0;
    double width = 0;
    for (int seed = 0; seed < kSeeds; ++seed) {
      const auto x = bubbling(f0, 0.15, 1000, 5000, 500 + static_cast<unsigned>(seed));
      const FrequencyEstimate f = dominant_frequency_with_uncertainty(x, 1000, 4, 0.5);
      hits += std::abs(f.frequency.value - f0) <= f.frequency.half_width();
      width += f.frequency.half_width() / kSeeds;
    }
    INFO("f0 = " << f0 << " Hz: covered " << hits << " of " << kSeeds << ", mean half-width " << width << " Hz");
    CHECK(hits >= 0.90 * kSeeds);
    CHECK(hits <= 0.98 * kSeeds);
  }
}

TEST_CASE("bad frequency requests are rejected", "[signal][frequency]") {
  CHECK_THROWS(dominant_frequency_with_uncertainty(std::vector<double>(10, 1.0), 1000, 4));
  CHECK_THROWS(dominant_frequency_with_uncertainty(std::vector<double>(100, 1.0), 1000, 1));
}
