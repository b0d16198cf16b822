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
// checks at 5 s (tests/unit/signal/frequency_estimate_test.cpp).
inline constexpr double kPeriodsPerSegment = 4.0;
inline constexpr std::size_t kFewestSegments = 4;

// K for `values` (uniformly sampled at `sample_rate` Hz): floor(window x f / kPeriodsPerSegment)
// with f the window's Welch peak (welch_spectrum's default segments, peaks from half its bin up),
// at least kFewestSegments (even where the window is too short for them: the estimate then refuses it)
// and otherwise at most one segment per 8 samples.
std::size_t segments_for(const std::vector<double>& values, double sample_rate);

// `values` uniformly sampled at `sample_rate` Hz; `segments` 0 takes segments_for(); peaks at or
// above `min_frequency`, or from half a segment's bin up where it is negative.
// Throws std::invalid_argument unless 2 <= segments and each segment holds at least 8 samples.
FrequencyEstimate dominant_frequency_with_uncertainty(const std::vector<double>& values, double sample_rate,
                                                      std::size_t segments = 0, double min_frequency = -1.0);

}  // namespace cfddem::signal
