// The dominant frequency with its uncertainty (frequency_estimate.hpp) on noisy quasi-periodic
// signals of known frequency: a sine whose phase diffuses (a Lorentzian line of known centre, as a
// bubbling bed's pressure shows) plus white noise. Over many seeds the nominal 95 % interval must
// cover the centre 90-98 % of the time, at every window length, with as many segments as the
// window holds (segments_for), and narrow as the window grows.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "studies/signal/frequency_estimate.hpp"
#include "tests/unit/signal/bubbling_signal.hpp"

using namespace cfddem::signal;

using cfddem::test::bubbling;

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

TEST_CASE("a window holds as many segments as it has four dominant periods, at least four of two periods", "[signal][frequency]") {
  // A clean 2.37 Hz sine: 5 s hold 11.85 periods (2 segments' worth: four are taken), 10 s 23.7 (5),
  // 20 s 47.4 (11), 40 s 94.8 (23).
  for (const auto& [seconds, segments] : {std::pair{5, 4}, {10, 5}, {20, 11}, {40, 23}}) {
    const auto x = bubbling(2.37, 0.0, 1000, static_cast<std::size_t>(1000 * seconds), 3);
    CHECK(segments_for(x, 1000) == static_cast<std::size_t>(segments));
    const FrequencyEstimate f = dominant_frequency_with_uncertainty(x, 1000);
    CHECK(f.segment_peaks.size() == static_cast<std::size_t>(segments));
    CHECK(f.frequency.value == Approx(2.37).margin(0.05 * f.resolution));
  }
  // Under eight periods, segments of two: 3 s hold 7.1 periods (three), 1.5 s 3.6 (two, the fewest).
  CHECK(segments_for(bubbling(2.37, 0.0, 1000, 3000, 3), 1000) == 3);
  CHECK(segments_for(bubbling(2.37, 0.0, 1000, 1500, 3), 1000) == 2);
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

TEST_CASE("a 3 s window, the experiment's trace, takes segments of two periods and keeps its coverage", "[signal][frequency][coverage]") {
  // The reference bed's measured trace is 3 s long (validation-data/vanwachem2001): 6.4 periods at
  // 2.14 Hz. Four segments of 0.75 s (1.6 periods) would pull the peak low by 0.1 Hz and cover 359
  // of these 400 seeds (0.15 Hz line); segments_for takes three of 1 s (four of 0.75 s at 2.8 Hz,
  // 8.4 periods; the count follows the window's own peak, so a broad line varies it).
  constexpr int kSeeds = 400;
  for (const double linewidth : {0.15, 0.4}) {
    for (const double f0 : {2.14, 2.8}) {
      int hits = 0;
      double width = 0, bias = 0;
      for (int seed = 0; seed < kSeeds; ++seed) {
        const auto x = bubbling(f0, linewidth, 1000, 3000, 20000 + static_cast<unsigned>(seed));
        const FrequencyEstimate f = dominant_frequency_with_uncertainty(x, 1000);
        hits += std::abs(f.frequency.value - f0) <= f.frequency.half_width();
        width += f.frequency.half_width() / kSeeds;
        bias += (f.frequency.value - f0) / kSeeds;
      }
      INFO("line " << linewidth << " Hz, f0 " << f0 << " Hz: covered " << hits << " of " << kSeeds << ", mean half-width "
                   << width << " Hz, bias " << bias << " Hz");
      CHECK(hits >= 0.90 * kSeeds);
      CHECK(hits <= 0.98 * kSeeds);
      CHECK(std::abs(bias) < 0.1 * width);
    }
  }
}
