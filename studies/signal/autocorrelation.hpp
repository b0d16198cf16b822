#pragma once
// Autocorrelation of a sampled signal and its integrated autocorrelation time, the factor by which
// correlation inflates the variance of a mean: var(mean) = tau_int sigma^2 / n for n samples, so the
// series holds n / tau_int effectively independent ones.
#include <cstddef>
#include <vector>

namespace cfddem::signal {

// rho_k = gamma_k / gamma_0 for k = 0 .. max_lag (biased autocovariance, divisor n, which keeps the
// sequence positive definite), by FFT (Eigen) of the mean-removed series padded to 2n.
std::vector<double> autocorrelation(const std::vector<double>& values, std::size_t max_lag);

struct CorrelationTime {
  double tau;          // tau_int = 1 + 2 sum_k rho_k, in samples (1 for white noise)
  std::size_t lags;    // lags summed
};

// tau_int by Geyer's (1992) initial monotone sequence estimator (Stat. Sci. 7:473): the sums of
// adjacent pairs Gamma_m = gamma_2m + gamma_2m+1 of a stationary series are positive and
// decreasing, so the sum stops at the first Gamma_m <= 0 and each Gamma_m is capped by the one
// before. At least 1 (a series cannot hold more independent samples than it has).
CorrelationTime integrated_autocorrelation_time(const std::vector<double>& values);

}  // namespace cfddem::signal
