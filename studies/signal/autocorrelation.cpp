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
  // Wiener-Khinchin on the zero-padded series: any length from 2n - 1 up leaves no wrap-around into
  // the lags; a power of two keeps the FFT at n log n, where a length with a large prime factor
  // costs up to n^2 (kissfft's generic butterfly).
  std::size_t length = 1;
  while (length < 2 * n) length *= 2;
  std::vector<double> padded(length, 0.0);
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
  constexpr double kWindowFactor = 5;
  const std::vector<double> rho = autocorrelation(values, values.size() - 1);
  double tau = 1;
  std::size_t m = 1;
  for (; m < rho.size(); ++m) {
    tau += 2 * rho[m];
    if (static_cast<double>(m) >= kWindowFactor * tau) break;
  }
  // Subtracting the sample mean lowers every rho_k by about tau / n (Madras & Sokal 1988, J. Stat.
  // Phys. 50:109, appendix), so the window's 2M + 1 lags miss tau (2M + 1) / n of it.
  const double n = static_cast<double>(values.size());
  const double kept = 1 - (2 * static_cast<double>(m) + 1) / n;
  if (kept > 0.5) tau /= kept;
  return {std::max(1.0, tau), std::min(m, rho.size() - 1)};
}

}  // namespace cfddem::signal
