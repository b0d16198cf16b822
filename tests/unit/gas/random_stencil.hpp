#pragma once
// Random 7-point test systems for the gas solver's linear algebra.
#include <algorithm>
#include <random>

#include "solver/gas/stencil_system.hpp"

namespace cfddem::gas::testing {

// A diffusion-like 7-point system with random positive couplings (symmetric when `symmetric`),
// strictly diagonally dominant, so it has a unique solution (positive definite when symmetric).
inline void fill(StencilSystem& s, bool symmetric, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coef(0.1, 2.0);
  const auto& d = s.dims();
  const std::size_t stride[3] = {1, static_cast<std::size_t>(d[0]), static_cast<std::size_t>(d[0]) * d[1]};
  for (auto& a : s.neighbour) std::fill(a.begin(), a.end(), 0.0);
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const int q[3] = {i, j, k};
        const std::size_t n = i + stride[1] * j + stride[2] * k;
        for (int b = 0; b < 3; ++b)
          if (q[b] + 1 < d[b]) {
            const double c = coef(rng);
            s.neighbour[2 * b + 1][n] = c;
            s.neighbour[2 * b][n + stride[b]] = symmetric ? c : coef(rng);
          }
      }
  for (std::size_t n = 0; n < s.size(); ++n) {
    double sum = 0;
    for (const auto& a : s.neighbour) sum += a[n];
    s.diagonal[n] = sum + 0.05 + 0.1 * coef(rng);
    s.rhs[static_cast<Eigen::Index>(n)] = coef(rng) - 1.0;
  }
}

}  // namespace cfddem::gas::testing
