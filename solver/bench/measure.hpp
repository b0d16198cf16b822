#pragma once
// Timing for benchmarks: medians of repeated runs on a monotonic clock. Benchmarks print
// figures (JSON with --json); tests never time anything.
#include <functional>
#include <vector>

namespace cfddem::bench {

// Seconds taken by fn(), once.
double seconds(const std::function<void()>& fn);

// The median (and all samples) of `repeats` timings of fn(), after `warmup` untimed calls.
struct Timing {
  double median;
  std::vector<double> samples;
};
Timing time_median(const std::function<void()>& fn, int repeats, int warmup = 1);

double median(std::vector<double> values);

}  // namespace cfddem::bench
