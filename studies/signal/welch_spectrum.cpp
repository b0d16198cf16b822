#include "studies/signal/welch_spectrum.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>

#include <unsupported/Eigen/FFT>

namespace cfddem::signal {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::size_t default_segment(std::size_t n) { return n / 2; }

// Periodic Hann window, the usual choice for spectral estimation.
std::vector<double> hann(std::size_t n) {
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i) w[i] = 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(i) / static_cast<double>(n));
  return w;
}

}  // namespace

PowerSpectrum welch_spectrum(const std::vector<double>& values, double fs, WelchOptions o) {
  const std::size_t n = values.size();
  const std::size_t m = o.segment_length == 0 ? default_segment(n) : o.segment_length;
  if (!(fs > 0.0) || m < 4 || m > n || o.overlap < 0.0 || o.overlap >= 1.0) {
    throw std::invalid_argument("welch_spectrum: needs fs > 0, 4 <= segment <= samples, overlap in [0, 1)");
  }
  const auto step = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(static_cast<double>(m) * (1.0 - o.overlap))));
  const auto window = hann(m);
  double window_power = 0.0;
  for (const double w : window) window_power += w * w;

  const std::size_t bins = m / 2 + 1;
  PowerSpectrum out{std::vector<double>(bins), std::vector<double>(bins, 0.0), fs / static_cast<double>(m), 0, m};
  Eigen::FFT<double> fft;
  std::vector<double> segment(m);
  std::vector<std::complex<double>> spectrum;
  for (std::size_t start = 0; start + m <= n; start += step, ++out.segments) {
    double mean = 0.0;
    for (std::size_t i = 0; i < m; ++i) mean += values[start + i];
    mean /= static_cast<double>(m);
    for (std::size_t i = 0; i < m; ++i) segment[i] = (values[start + i] - mean) * window[i];
    fft.fwd(spectrum, segment);
    for (std::size_t k = 0; k < bins; ++k) out.density[k] += std::norm(spectrum[k]);
  }
  for (std::size_t k = 0; k < bins; ++k) {
    const bool unpaired = k == 0 || (m % 2 == 0 && k == m / 2);  // DC and Nyquist have no mirror bin
    out.density[k] *= (unpaired ? 1.0 : 2.0) / (fs * window_power * static_cast<double>(out.segments));
    out.frequency[k] = static_cast<double>(k) * out.resolution;
  }
  return out;
}

Peak dominant_peak(const PowerSpectrum& s, double min_frequency) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < s.density.size(); ++k) {
    if (s.frequency[k] >= min_frequency && (best == 0 || s.density[k] > s.density[best])) best = k;
  }
  if (best == 0) throw std::invalid_argument("dominant_peak: no bin above the minimum frequency");
  if (best + 1 >= s.density.size()) return {s.frequency[best], s.density[best]};
  const double a = s.density[best - 1], b = s.density[best], c = s.density[best + 1];
  if (!(a > 0.0 && c > 0.0)) return {s.frequency[best], b};
  // A parabola through the log densities: a Hann window's main lobe is close to a Gaussian,
  // whose log is exactly a parabola, so the vertex lands within a few hundredths of a bin.
  const double la = std::log(a), lb = std::log(b), lc = std::log(c);
  const double denom = la - 2.0 * lb + lc;
  const double shift = denom < 0.0 ? 0.5 * (la - lc) / denom : 0.0;  // |shift| <= 1/2
  return {s.frequency[best] + shift * s.resolution, std::exp(lb - 0.25 * (la - lc) * shift)};
}

double total_power(const PowerSpectrum& s) {
  double sum = 0.0;
  for (const double d : s.density) sum += d;
  return sum * s.resolution;
}

}  // namespace cfddem::signal
