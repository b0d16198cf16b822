#include <Eigen/Dense>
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
  // A very slightly different matrix: CG on the old factors needs at most the refresh limit of
  // 3 iterations, so the factors are kept.
  for (auto& d : s.diagonal) d *= 1.0001;
  const Vector exact = Eigen::MatrixXd(s.matrix()).ldlt().solve(s.rhs);
  const int near = solver.solve(s.matrix(), s.rhs, x);
  CHECK(near > 1);
  CHECK(near <= 3);
  CHECK(solver.refactorisations() == 1);
  CHECK((x - exact).norm() < 1e-9 * exact.norm());
  // A matrix drifted further (as over many SIMPLE iterations): more than 3 iterations, still
  // converged, and the factors are refreshed from it: solving it again takes one iteration.
  for (auto& d : s.diagonal) d *= 1.01;
  const Vector exact_drift = Eigen::MatrixXd(s.matrix()).ldlt().solve(s.rhs);
  x.setZero();
  const int drifted = solver.solve(s.matrix(), s.rhs, x);
  INFO("iterations on the drifted matrix: " << drifted);
  CHECK(drifted > 3);
  CHECK(drifted <= 12);
  CHECK(solver.refactorisations() == 2);
  CHECK((x - exact_drift).norm() < 1e-9 * exact_drift.norm());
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
