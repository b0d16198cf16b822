#pragma once
// The p' test matrix of pressure_libraries/ and pressure_multigrid/: the 7-point stencil of an
// nx x ny x nz grid (x fastest) with face coefficients drawn in [0.5, 2] (a bubbling bed's eps varies
// across faces) and the top row Dirichlet, as in the solver; and the median wall time of a piece of work.
#include <Eigen/Sparse>
#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

template <class Matrix>
Matrix p_prime_test_matrix(int nx, int ny, int nz) {
  std::mt19937 g(1);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  auto id = [&](int i, int j, int k) { return i + nx * (j + ny * k); };
  const int n = nx * ny * nz;
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> diag(n, 0.0);
  auto face = [&](int a, int b) {
    const double c = u(g);
    t.emplace_back(a, b, -c);
    t.emplace_back(b, a, -c);
    diag[a] += c;
    diag[b] += c;
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (i + 1 < nx) face(id(i, j, k), id(i + 1, j, k));
        if (j + 1 < ny) face(id(i, j, k), id(i, j + 1, k));
        if (k + 1 < nz) face(id(i, j, k), id(i, j, k + 1));
      }
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) diag[id(i, j, nz - 1)] += 1.0;
  for (int a = 0; a < n; ++a) t.emplace_back(a, a, diag[a]);
  Matrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

template <class F>
double median_ms(F f, int repeats = 15) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
