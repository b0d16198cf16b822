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

// tau_int by Sokal's automatic window (Sokal 1997, "Monte Carlo methods in statistical mechanics",
// section 3; as emcee does): tau(M) = 1 + 2 sum_{k=1..M} rho_k at the smallest M >= 5 tau(M). The
// window must reach past the negative lobes of an oscillating autocorrelation (a bubbling bed's
// pressure): a rule that stops at the first negative pair (Geyer's initial sequences, exact for
// reversible Markov chains) counts only the first lobe there and overstates tau several times.
// Corrected for the bias the sample mean puts into rho (Madras & Sokal 1988). At least 1 (a series
// cannot hold more independent samples than it has). On a quasi-periodic AR(2) (period 100 samples,
// decay 200) it still reads 2x high, so intervals there are conservative.
CorrelationTime integrated_autocorrelation_time(const std::vector<double>& values);

}  // namespace cfddem::signal
