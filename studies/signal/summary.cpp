#include "studies/signal/summary.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cfddem::signal {

Summary summarize(const std::vector<double>& v) {
  if (v.size() < 2) throw std::invalid_argument("summarize: needs at least two values");
  const auto n = static_cast<double>(v.size());
  double mean = 0.0;
  for (const double x : v) mean += x;
  mean /= n;
  double squares = 0.0;  // two-pass: no cancellation for signals with a large mean (pressure ~500 Pa)
  for (const double x : v) squares += (x - mean) * (x - mean);
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return {v.size(), mean, std::sqrt(squares / (n - 1.0)), *lo, *hi};
}

}  // namespace cfddem::signal
