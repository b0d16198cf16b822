#include "studies/signal/autocorrelation.hpp"

#include <algorithm>
#include <complex>
#include <stdexcept>
#include <unsupported/Eigen/FFT>

namespace cfddem::signal {

std::vector<double> autocorrelation(const std::vector<double>& values, std::size_t max_lag) {
  const std::size_t n = values.size();
  if (n < 2) throw std::invalid_argument("autocorrelation: needs at least two values");
  max_lag = std::min(max_lag, n - 1);
  double mean = 0;
  for (const double x : values) mean += x;
  mean /= static_cast<double>(n);
  // Wiener-Khinchin on the zero-padded series: no wrap-around into the lags.
  std::vector<double> padded(2 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) padded[i] = values[i] - mean;
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, padded);
  for (auto& c : spectrum) c = std::norm(c);
  std::vector<double> covariance;
  fft.inv(covariance, spectrum);
  std::vector<double> rho(max_lag + 1);
  const double variance = covariance[0];
  for (std::size_t k = 0; k <= max_lag; ++k) rho[k] = variance > 0 ? covariance[k] / variance : (k == 0 ? 1.0 : 0.0);
  return rho;
}

CorrelationTime integrated_autocorrelation_time(const std::vector<double>& values) {
  const std::vector<double> rho = autocorrelation(values, values.size() - 1);
  double sum = 0;  // sum of Gamma_m over rho (gamma_0 = 1)
  double previous = 2.0;
  std::size_t m = 0;
  for (; 2 * m + 1 < rho.size(); ++m) {
    const double pair = std::min(rho[2 * m] + rho[2 * m + 1], previous);
    if (pair <= 0) break;
    sum += pair;
    previous = pair;
  }
  return {std::max(1.0, 2 * sum - 1), 2 * m};
}

}  // namespace cfddem::signal
