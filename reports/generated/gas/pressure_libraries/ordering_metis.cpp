// Fill and factorisation time of the p' pattern (7-point, face coefficients in [0.5, 2], outlet
// row Dirichlet) under Eigen's AMD and METIS orderings; see README.md. Not part of the build.
#include <iostream>
#include <Eigen/SparseCholesky>
#include <Eigen/MetisSupport>
#include <chrono>
#include <cstdio>
#include <random>
using Sp = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
Sp matrix(int nx, int ny, int nz) {
  std::mt19937 rng(1); std::uniform_real_distribution<double> u(0.5, 2.0);
  auto id = [&](int i, int j, int k) { return i + nx * (j + ny * k); };
  std::vector<Eigen::Triplet<double>> t; const int n = nx * ny * nz; std::vector<double> diag(n, 0);
  auto link = [&](int a, int b) { double c = u(rng); t.push_back({a, b, -c}); t.push_back({b, a, -c}); diag[a] += c; diag[b] += c; };
  for (int k = 0; k < nz; ++k) for (int j = 0; j < ny; ++j) for (int i = 0; i < nx; ++i) {
    if (i + 1 < nx) link(id(i,j,k), id(i+1,j,k));
    if (j + 1 < ny) link(id(i,j,k), id(i,j+1,k));
    if (k + 1 < nz) link(id(i,j,k), id(i,j,k+1));
  }
  for (int i = 0; i < n; ++i) t.push_back({i, i, diag[i] + (i >= n - nx * ny ? 1.0 : 0.0)});
  Sp a(n, n); a.setFromTriplets(t.begin(), t.end()); return a;
}
template <class Solver> void run(const char* name, const Sp& a) {
  Solver s; s.analyzePattern(a);
  double best = 1e9; for (int r = 0; r < 5; ++r) { auto t0 = std::chrono::steady_clock::now(); s.factorize(a);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()); }
  Eigen::VectorXd b = Eigen::VectorXd::Ones(a.rows()); double bs = 1e9; Eigen::VectorXd x;
  for (int r = 0; r < 9; ++r) { auto t0 = std::chrono::steady_clock::now(); x = s.solve(b);
    bs = std::min(bs, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()); }
  long nnz = s.matrixL().nestedExpression().nonZeros(); double flops = 0;
  const auto& L = s.matrixL().nestedExpression();
  for (int j = 0; j < L.outerSize(); ++j) { double c = L.outerIndexPtr()[j+1] - L.outerIndexPtr()[j]; flops += c * c / 2; }
  std::printf("  %-6s nnz(L) %9ld  flops %.3g  factorise %.2f ms  solve %.3f ms  res %.1e\n", name, nnz, flops, best * 1e3, bs * 1e3, (a * x - b).norm() / b.norm());
}
int main() {
  int g[][3] = {{26,2,140},{33,3,183},{41,4,225},{41,4,112},{52,4,280}};
  for (auto& c : g) { Sp a = matrix(c[0], c[1], c[2]); std::printf("%dx%dx%d (%ld cells)\n", c[0], c[1], c[2], (long)a.rows());
    run<Eigen::SimplicialLDLT<Sp, Eigen::Lower, Eigen::AMDOrdering<int>>>("AMD", a);
    run<Eigen::SimplicialLDLT<Sp, Eigen::Lower, Eigen::MetisOrdering<int>>>("METIS", a); }
}
