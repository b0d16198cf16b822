#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>

#include "solver/gas/pressure_solver.hpp"
#include "solver/gas/stencil_system.hpp"
#include "tests/unit/gas/random_stencil.hpp"

using namespace cfddem::gas;
using cfddem::gas::testing::fill;


TEST_CASE("the preallocated 7-point matrix holds exactly the assembled coefficients", "[gas]") {
  for (const Index3 dims : {Index3{5, 1, 7}, Index3{1, 4, 1}, Index3{3, 2, 4}, Index3{1, 1, 6}}) {
    StencilSystem s(dims);
    fill(s, false, 7);
    const Eigen::MatrixXd a = Eigen::MatrixXd(s.matrix());
    // Row sums: a_P - sum a_nb, independent of the pattern bookkeeping.
    for (std::size_t n = 0; n < s.size(); ++n) {
      double expected = s.diagonal[n];
      for (const auto& nb : s.neighbour) expected -= nb[n];
      CHECK(a.row(static_cast<Eigen::Index>(n)).sum() == Approx(expected).margin(1e-13));
      CHECK(a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n)) == s.diagonal[n]);
    }
    Vector x = Vector::Zero(static_cast<Eigen::Index>(s.size()));
    s.solve_bicgstab(1e-12, x);
    const Vector exact = a.lu().solve(s.rhs);
    CHECK((x - exact).norm() < 1e-9 * exact.norm());
  }
}

TEST_CASE("every pressure solver kind gives the same correction", "[gas]") {
  StencilSystem s({6, 3, 9});
  fill(s, true, 11);
  const Eigen::MatrixXd a = Eigen::MatrixXd(s.matrix());
  const Vector exact = a.ldlt().solve(s.rhs);
  for (const auto kind : {PressureSolverKind::conjugate_gradient_ic, PressureSolverKind::conjugate_gradient_diagonal,
                          PressureSolverKind::simplicial_ldlt}) {
    PressureSolver solver({6, 3, 9}, kind, 1e-12);
    Vector x = Vector::Zero(exact.size());
    solver.solve(s.matrix(), s.rhs, x);
    CHECK((x - exact).norm() < 1e-9 * exact.norm());
    // A second call with new coefficients on the same pattern (LDLT reuses its analysis).
    fill(s, true, 12);
    const Vector exact2 = Eigen::MatrixXd(s.matrix()).ldlt().solve(s.rhs);
    solver.solve(s.matrix(), s.rhs, x);
    CHECK((x - exact2).norm() < 1e-9 * exact2.norm());
    fill(s, true, 11);
  }
}

TEST_CASE("a reused LDLT factorisation preconditions CG to the same answer and is refreshed on drift", "[gas]") {
  StencilSystem s({6, 3, 9});
  fill(s, true, 21);
  PressureSolver solver({6, 3, 9}, PressureSolverKind::simplicial_ldlt, 1e-12, /*reuse_factorisation=*/true);
  Vector x = Vector::Zero(static_cast<Eigen::Index>(s.size()));
  CHECK(solver.solve(s.matrix(), s.rhs, x) == 1);  // first call factorises
  // A very slightly different matrix: CG on the old factors needs 2-3 iterations; this first solve
  // on them sets the count the later ones are weighed against, so the factors are kept.
  REQUIRE(solver.refresh_after_iterations() > 3);
  REQUIRE(solver.refresh_after_iterations() < 6);
  for (auto& d : s.diagonal) d *= 1.0001;
  const Vector exact = Eigen::MatrixXd(s.matrix()).ldlt().solve(s.rhs);
  const int near = solver.solve(s.matrix(), s.rhs, x);
  CHECK(near > 1);
  CHECK(near <= 3);
  CHECK(solver.refactorisations() == 1);
  CHECK((x - exact).norm() < 1e-9 * exact.norm());
  // Matrices drifting further (as over many SIMPLE iterations): CG takes more iterations and still
  // converges; once those beyond the first solve's have cost a factorisation, the factors are
  // refreshed from the last matrix: solving it again takes one iteration.
  int drifted = near, drifts = 0;
  Vector exact_drift;
  while (solver.refactorisations() == 1) {
    REQUIRE(++drifts < 20);
    for (auto& d : s.diagonal) d *= 1.01;
    exact_drift = Eigen::MatrixXd(s.matrix()).ldlt().solve(s.rhs);
    x.setZero();
    drifted = solver.solve(s.matrix(), s.rhs, x);
    REQUIRE(drifted <= 12);  // converged on the kept factors, not the abrupt-change fallback
    CHECK((x - exact_drift).norm() < 1e-9 * exact_drift.norm());
  }
  INFO("iterations on the last drifted matrix: " << drifted);
  CHECK(drifted > near);
  CHECK(solver.refactorisations() == 2);
  x.setZero();
  CHECK(solver.solve(s.matrix(), s.rhs, x) == 0);  // Eigen counts the iterations before the one that converges
  CHECK(solver.refactorisations() == 2);
  CHECK((x - exact_drift).norm() < 1e-9 * exact_drift.norm());
  // A very different matrix: CG on the stale factors stalls, so it refactorises, still exact.
  fill(s, true, 99);
  for (auto& a : s.neighbour[4]) a *= 30;
  for (auto& a : s.neighbour[5]) a *= 30;
  for (std::size_t n = 0; n < s.size(); ++n) s.diagonal[n] += 29 * (s.neighbour[4][n] + s.neighbour[5][n]) / 30;
  const Vector exact2 = Eigen::MatrixXd(s.matrix()).ldlt().solve(s.rhs);
  solver.solve(s.matrix(), s.rhs, x);
  CHECK(solver.refactorisations() == 3);
  CHECK((x - exact2).norm() < 1e-9 * exact2.norm());
}

TEST_CASE("kept LDLT factors are refreshed once their CG iterations have cost a factorisation", "[gas]") {
  // A matrix drifting a little with every solve, as over a bubbling bed's SIMPLE iterations: the
  // solver refactorises exactly when the iterations the solves on the kept factors took beyond the
  // first of them reach refresh_after_iterations(), and every answer is the exact one.
  for (const Index3 dims : {Index3{26, 2, 60}, Index3{8, 4, 40}}) {
    INFO("grid " << dims[0] << "x" << dims[1] << "x" << dims[2]);
    StencilSystem s(dims);
    fill(s, true, 31);
    PressureSolver solver(dims, PressureSolverKind::simplicial_ldlt, 1e-12, /*reuse_factorisation=*/true);
    Vector x = Vector::Zero(static_cast<Eigen::Index>(s.size()));
    REQUIRE(solver.solve(s.matrix(), s.rhs, x) == 1);
    const double threshold = solver.refresh_after_iterations();
    INFO("refresh after " << threshold << " iterations");
    REQUIRE(threshold > 3);
    std::mt19937 g(5);
    std::uniform_real_distribution<double> jitter(0.997, 1.003);
    long extra = 0;
    int first = -1, expected_refactorisations = 1, refreshes = 0;
    for (int solve = 0; solve < 60; ++solve) {
      for (auto& d : s.diagonal) d *= jitter(g);
      const Vector exact = Eigen::MatrixXd(s.matrix()).ldlt().solve(s.rhs);
      const int iterations = solver.solve(s.matrix(), s.rhs, x);
      REQUIRE(iterations <= 12);  // never the abrupt-change fallback here
      if (first < 0) first = iterations;
      extra += std::max(0, iterations - first);
      if (static_cast<double>(extra) >= threshold) {
        ++expected_refactorisations;
        ++refreshes;
        first = -1;
        extra = 0;
      }
      REQUIRE(solver.refactorisations() == expected_refactorisations);
      CHECK((x - exact).norm() < 1e-9 * exact.norm());
    }
    CHECK(refreshes >= 3);  // the drift made it refresh, more than once
  }
}

TEST_CASE("a looser solve on kept LDLT factors stops at its own tolerance and leaves the refresh to the final ones",
          "[gas][pressure]") {
  const Index3 dims{26, 2, 60};
  StencilSystem s(dims);
  fill(s, true, 41);
  PressureSolver solver(dims, PressureSolverKind::simplicial_ldlt, 1e-12, /*reuse_factorisation=*/true);
  Vector x = Vector::Zero(static_cast<Eigen::Index>(s.size()));
  REQUIRE(solver.solve(s.matrix(), s.rhs, x) == 1);
  std::mt19937 g(7);
  std::uniform_real_distribution<double> jitter(0.99, 1.01);
  int loose_total = 0, tight_total = 0;
  // A drift that would refresh the factors within a few final solves (the test above): looser
  // solves on it take fewer iterations, meet their own tolerance, and never refactorise.
  for (int solve = 0; solve < 30; ++solve) {
    for (auto& d : s.diagonal) d *= jitter(g);
    x.setZero();
    const int loose = solver.solve(s.matrix(), s.rhs, x, 1, 1e-2);
    REQUIRE(loose <= 12);
    CHECK((s.rhs - s.matrix() * x).norm() <= 1e-2 * s.rhs.norm());
    loose_total += loose;
  }
  CHECK(solver.refactorisations() == 1);
  // The final solves on the same drifted factors: tighter, dearer, and they count toward the refresh.
  int tight_solves = 0;
  while (solver.refactorisations() == 1) {
    REQUIRE(++tight_solves < 30);
    for (auto& d : s.diagonal) d *= jitter(g);
    x.setZero();
    tight_total += solver.solve(s.matrix(), s.rhs, x);
  }
  CHECK(loose_total / 30.0 < static_cast<double>(tight_total) / tight_solves);
}
