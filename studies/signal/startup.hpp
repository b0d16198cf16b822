#pragma once
// The end of a run's start-up transient, so that statistics start where the signal is stationary:
// MSER-5 (White 1997, Simulation 69:323; White, Cobb & Spratt 2000). The series is cut into
// consecutive means of 5 samples Z_1 .. Z_k; dropping the first d of them leaves the marginal
// standard error MSER(d) = sum_{j > d} (Z_j - mean_d)^2 / (k - d)^2, and the truncation is the d
// that minimises it over d <= k/2. A minimum at k/2 means no stationary part was found.
#include <cstddef>

#include "studies/signal/time_series.hpp"

namespace cfddem::signal {

struct Truncation {
  std::size_t samples = 0;  // samples to drop from the start
  double time = 0;          // the first time kept
  bool stationary = true;   // false when the minimum lies at the search limit (half the series)
};

// Throws std::invalid_argument for fewer than 20 samples (4 batches).
Truncation mser5(const TimeSeries& series);

}  // namespace cfddem::signal
