#pragma once
// The dominant frequency of a signal with its uncertainty: the window is cut into K equal,
// non-overlapping segments, each segment's periodogram (Hann) gives its peak (welch_spectrum.hpp,
// refined within the bin), and the estimate is their mean with SE = SD / sqrt(K) and K - 1 degrees
// of freedom. Segments that do not overlap are nearly independent for a signal whose correlation
// time is shorter than a segment, which a bubbling bed's is (about one bubble period).
#include <cstddef>
#include <vector>

#include "studies/signal/estimate.hpp"

namespace cfddem::signal {

struct FrequencyEstimate {
  Estimate frequency;      // Hz; effective_samples = K
  double resolution = 0;   // Hz, of one segment's periodogram (K / window length)
  std::vector<double> segment_peaks;  // Hz
};

// `values` uniformly sampled at `sample_rate` Hz; peaks at or above `min_frequency`.
// Throws std::invalid_argument unless 2 <= segments and each segment holds at least 8 samples.
FrequencyEstimate dominant_frequency_with_uncertainty(const std::vector<double>& values, double sample_rate,
                                                      std::size_t segments = 4, double min_frequency = 0.0);

}  // namespace cfddem::signal
