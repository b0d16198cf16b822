// The dominant frequency with its uncertainty (frequency_estimate.hpp) on noisy quasi-periodic
// signals of known frequency: a sine whose phase diffuses (a Lorentzian line of known centre, as a
// bubbling bed's pressure shows) plus white noise. Over many seeds the nominal 95 % interval must
// cover the centre 90-98 % of the time, at every window length, with as many segments as the
// window holds (segments_for), and narrow as the window grows.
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

TEST_CASE("a window holds as many segments as it has four dominant periods, and never fewer than four", "[signal][frequency]") {
  // A clean 2.37 Hz sine: 5 s hold 11.85 periods (2 segments' worth: four are taken), 10 s 23.7 (5),
  // 20 s 47.4 (11), 40 s 94.8 (23).
  for (const auto& [seconds, segments] : {std::pair{5, 4}, {10, 5}, {20, 11}, {40, 23}}) {
    const auto x = bubbling(2.37, 0.0, 1000, static_cast<std::size_t>(1000 * seconds), 3);
    CHECK(segments_for(x, 1000) == static_cast<std::size_t>(segments));
    const FrequencyEstimate f = dominant_frequency_with_uncertainty(x, 1000);
    CHECK(f.segment_peaks.size() == static_cast<std::size_t>(segments));
    CHECK(f.frequency.value == Approx(2.37).margin(0.05 * f.resolution));
  }
  CHECK(segments_for(std::vector<double>(20, 1.0), 1000) == 4);  // too few samples for four: refused
  CHECK_THROWS(dominant_frequency_with_uncertainty(std::vector<double>(20, 1.0), 1000));
}

TEST_CASE("with the window's own segments the intervals keep their coverage and narrow as 1 / sqrt(window)", "[signal][frequency][coverage]") {
  constexpr int kSeeds = 300;
  for (const double linewidth : {0.15, 0.4}) {
    for (const double f0 : {2.1, 2.5, 3.13}) {
      double width_5s = 0;
      for (const int seconds : {5, 10, 20}) {
        int hits = 0;
        double width = 0;
        for (int seed = 0; seed < kSeeds; ++seed) {
          const auto x = bubbling(f0, linewidth, 1000, static_cast<std::size_t>(1000 * seconds), 9000 + static_cast<unsigned>(seed));
          const FrequencyEstimate f = dominant_frequency_with_uncertainty(x, 1000);
          hits += std::abs(f.frequency.value - f0) <= f.frequency.half_width();
          width += f.frequency.half_width() / kSeeds;
        }
        if (seconds == 5) width_5s = width;
        INFO("line " << linewidth << " Hz, f0 " << f0 << " Hz, " << seconds << " s: covered " << hits << " of "
                     << kSeeds << ", mean half-width " << width << " Hz (5 s: " << width_5s << ")");
        CHECK(hits >= 0.90 * kSeeds);
        CHECK(hits <= 0.98 * kSeeds);
        // 1 / sqrt(window) would give 0.71 at 10 s and 0.5 at 20 s; four segments at 5 s pay t(3) = 3.18
        // where 20 s pays t(10 or so) = 2.2, so the narrowing is faster than that.
        if (seconds == 10) CHECK(width < 0.75 * width_5s);
        if (seconds == 20) CHECK(width < 0.5 * width_5s);
      }
    }
  }
}

TEST_CASE("bad frequency requests are rejected", "[signal][frequency]") {
  CHECK_THROWS(dominant_frequency_with_uncertainty(std::vector<double>(10, 1.0), 1000, 4));
  CHECK_THROWS(dominant_frequency_with_uncertainty(std::vector<double>(100, 1.0), 1000, 1));
}
