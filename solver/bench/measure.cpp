#include "solver/bench/measure.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace cfddem::bench {

double seconds(const std::function<void()>& fn) {
  const auto start = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v) {
  if (v.empty()) throw std::invalid_argument("median of no values");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Timing time_median(const std::function<void()>& fn, int repeats, int warmup) {
  for (int i = 0; i < warmup; ++i) fn();
  Timing t{0.0, {}};
  for (int i = 0; i < repeats; ++i) t.samples.push_back(seconds(fn));
  t.median = median(t.samples);
  return t;
}

}  // namespace cfddem::bench
