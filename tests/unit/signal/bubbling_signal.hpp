#pragma once
// A stand-in for a bubbling bed's pressure with a known dominant frequency: a sine whose phase
// diffuses (a Lorentzian line of centre f0 and half-width `linewidth` Hz) plus white noise.
#include <cmath>
#include <random>
#include <vector>

namespace cfddem::test {

// Phase random walk of variance 2 pi linewidth / fs per sample.
inline std::vector<double> bubbling(double f0, double linewidth, double fs, std::size_t n, unsigned seed) {
  constexpr double kPi = 3.14159265358979323846;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> e(0.0, 1.0);
  std::uniform_real_distribution<double> start(0.0, 2 * kPi);
  std::vector<double> x(n);
  double phase = start(rng);
  const double step = std::sqrt(2 * kPi * linewidth / fs);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = 500 + 80 * std::sin(2 * kPi * f0 * static_cast<double>(i) / fs + phase) + 30 * e(rng);
    phase += step * e(rng);
  }
  return x;
}

}  // namespace cfddem::test
