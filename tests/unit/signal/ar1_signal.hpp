#pragma once
// An AR(1) process of known statistics: x_t = phi x_{t-1} + e_t, e ~ N(0, 1), started in its
// stationary law N(0, 1 / (1 - phi^2)): mean `mean`, SD 1 / sqrt(1 - phi^2), tau_int
// (1 + phi) / (1 - phi), rho_k = phi^k.
#include <cmath>
#include <random>
#include <vector>

namespace cfddem::test {

inline std::vector<double> ar1(double phi, std::size_t n, std::mt19937_64& rng, double mean = 0) {
  std::normal_distribution<double> e(0.0, 1.0);
  std::vector<double> x(n);
  double state = e(rng) / std::sqrt(1 - phi * phi);
  for (auto& v : x) {
    v = mean + state;
    state = phi * state + e(rng);
  }
  return x;
}

inline std::vector<double> ar1(double phi, std::size_t n, unsigned seed, double mean = 0) {
  std::mt19937_64 rng(seed);
  return ar1(phi, n, rng, mean);
}

}  // namespace cfddem::test
