#include "studies/signal/startup.hpp"

#include <stdexcept>
#include <vector>

namespace cfddem::signal {

Truncation mser5(const TimeSeries& series) {
  constexpr std::size_t kBatch = 5;
  const std::size_t k = series.size() / kBatch;
  if (k < 4) throw std::invalid_argument("mser5: needs at least 20 samples");
  std::vector<double> z(k);
  for (std::size_t j = 0; j < k; ++j) {
    double sum = 0;
    for (std::size_t i = 0; i < kBatch; ++i) sum += series.values[j * kBatch + i];
    z[j] = sum / kBatch;
  }
  // Suffix sums of Z and Z^2 give each MSER(d) in O(1); the batch means are shifted by the
  // last one first, so that a large mean (500 Pa) does not cancel the spread.
  const double shift = z.back();
  double sum = 0, squares = 0;
  std::vector<double> suffix_sum(k + 1, 0.0), suffix_squares(k + 1, 0.0);
  for (std::size_t j = k; j-- > 0;) {
    const double y = z[j] - shift;
    sum += y;
    squares += y * y;
    suffix_sum[j] = sum;
    suffix_squares[j] = squares;
  }
  const std::size_t limit = k / 2;
  std::size_t best = 0;
  double best_value = 0;
  for (std::size_t d = 0; d <= limit; ++d) {
    const double m = static_cast<double>(k - d);
    const double spread = suffix_squares[d] - suffix_sum[d] * suffix_sum[d] / m;
    const double value = spread / (m * m);
    if (d == 0 || value < best_value) {
      best = d;
      best_value = value;
    }
  }
  const std::size_t samples = best * kBatch;
  return {samples, series.time[samples], best < limit};
}

}  // namespace cfddem::signal
