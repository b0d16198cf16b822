#pragma once
// Statistics of a correlated signal with their uncertainty: the mean and the standard deviation
// over a window, each with a standard error from the integrated autocorrelation time
// (autocorrelation.hpp) and a confidence interval from Student's t at the effective sample size.
#include <cstddef>
#include <vector>

#include "solver/core/quantiles.hpp"

namespace cfddem::signal {

struct Estimate {
  double value = 0;
  double standard_error = 0;
  double effective_samples = 0;  // n / tau_int of the series the estimate averages
  // Half-width of the two-sided interval at `level`: t_{(1 + level)/2, nu} standard_error with
  // nu = effective_samples - 1 (at least 1).
  double half_width(double level = 0.95) const;
};

// Mean: SE = s sqrt(tau_int / n).
Estimate mean_with_uncertainty(const std::vector<double>& values);

// Sample SD: the variance is the mean of (x - mean)^2 over n - tau_int instead of n - 1 (the bias of
// a correlated series' sample variance), a series with its own correlation time, and
// SE(SD) = SE(variance) / (2 SD) (delta method).
Estimate standard_deviation_with_uncertainty(const std::vector<double>& values);

// The quantiles live in core, where the run's own intervals use them too.
using core::normal_quantile;
using core::student_t_quantile;

}  // namespace cfddem::signal
