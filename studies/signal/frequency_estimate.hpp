#pragma once
// The dominant frequency of a signal with its uncertainty: the window is cut into K equal,
// non-overlapping segments, each segment's periodogram (Hann) gives its peak (welch_spectrum.hpp,
// refined within the bin), and the estimate is their mean with SE = SD / sqrt(K) and K - 1 degrees
// of freedom. Segments that do not overlap are nearly independent for a signal whose correlation
// time is shorter than a segment, which a bubbling bed's is (about one bubble period).
//
// K grows with the window (segments_for): a periodogram's peak does not settle as its segment
// lengthens (each bin of a segment's periodogram scatters by its own size however long the segment;
// Percival & Walden 1993, "Spectral Analysis for Physical Applications", ch. 6), so with K fixed the
// interval of a broad line stays as wide at 10 s as at 5 s. Segments of a fixed number of periods
// make the SE fall as 1 / sqrt(window) instead.
#include <cstddef>
#include <vector>

#include "studies/signal/estimate.hpp"

namespace cfddem::signal {

struct FrequencyEstimate {
  Estimate frequency;      // Hz; effective_samples = K
  double resolution = 0;   // Hz, of one segment's periodogram (K / window length)
  std::vector<double> segment_peaks;  // Hz
};

// Dominant periods a segment holds when the window allows, and the fewest segments taken: four
// segments of four periods each is the shortest window (16 periods, 6.4 s at 2.5 Hz) at which the
// two rules meet. Below it the window is cut into four shorter segments, as the coverage test
// checks at 5 s (tests/unit/signal/frequency_estimate_test.cpp), down to two periods each; a window
// of under eight periods gets fewer segments of two periods (at least two segments). Under two
// periods a segment's Hann periodogram pulls its peak low: by 5 % at 1.6 periods (2.14 Hz in four
// segments of a 3 s window, the experiment's trace), where the 95 % interval covers 90 % of the time
// and three segments cover 95 % (the same test).
inline constexpr double kPeriodsPerSegment = 4.0;
inline constexpr std::size_t kFewestSegments = 4;
inline constexpr double kFewestPeriodsPerSegment = 2.0;

// K for `values` (uniformly sampled at `sample_rate` Hz) from P = window x f, f the window's Welch
// peak (welch_spectrum's default segments, peaks from half its bin up): floor(P / kPeriodsPerSegment),
// at least kFewestSegments where P allows kFewestPeriodsPerSegment each, else floor(P /
// kFewestPeriodsPerSegment) and at least 2; at most one segment per 8 samples. A window of under
// 8 x kFewestSegments samples gets kFewestSegments, which the estimate refuses.
std::size_t segments_for(const std::vector<double>& values, double sample_rate);

// `values` uniformly sampled at `sample_rate` Hz; `segments` 0 takes segments_for(); peaks at or
// above `min_frequency`, or from half a segment's bin up where it is negative.
// Throws std::invalid_argument unless 2 <= segments and each segment holds at least 8 samples.
FrequencyEstimate dominant_frequency_with_uncertainty(const std::vector<double>& values, double sample_rate,
                                                      std::size_t segments = 0, double min_frequency = -1.0);

}  // namespace cfddem::signal
