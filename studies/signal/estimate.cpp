#include "studies/signal/estimate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "studies/signal/autocorrelation.hpp"
#include "studies/signal/summary.hpp"

namespace cfddem::signal {

namespace {

Estimate mean_estimate(const std::vector<double>& v) {
  if (v.size() < 3) throw std::invalid_argument("mean_with_uncertainty: needs at least three values");
  const double n = static_cast<double>(v.size());
  const Summary s = summarize(v);
  const double tau = integrated_autocorrelation_time(v).tau;
  return {s.mean, s.standard_deviation * std::sqrt(tau / n), n / tau};
}
}  // namespace

double Estimate::half_width(double level) const {
  if (!(level > 0 && level < 1)) throw std::invalid_argument("half_width: level must lie in (0, 1)");
  return student_t_quantile(0.5 * (1 + level), std::max(1.0, effective_samples - 1)) * standard_error;
}

Estimate mean_with_uncertainty(const std::vector<double>& values) { return mean_estimate(values); }

Estimate standard_deviation_with_uncertainty(const std::vector<double>& values) {
  if (values.size() < 3) throw std::invalid_argument("standard_deviation_with_uncertainty: needs at least three values");
  const double m = summarize(values).mean;
  std::vector<double> squares(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) squares[i] = (values[i] - m) * (values[i] - m);
  const Estimate variance = mean_estimate(squares);
  // E[sum (x - mean)^2] = n sigma^2 - n var(mean) = (n - tau_int) sigma^2: the divisor n - 1 of
  // white noise becomes n - tau_int for a correlated series.
  const double n = static_cast<double>(values.size());
  const double tau = integrated_autocorrelation_time(values).tau;
  const double unbiased = n / std::max(n - tau, 1.0);
  const double sd = std::sqrt(variance.value * unbiased);
  const double se = sd > 0 ? variance.standard_error * unbiased / (2 * sd) : 0.0;
  return {sd, se, variance.effective_samples};
}

}  // namespace cfddem::signal
