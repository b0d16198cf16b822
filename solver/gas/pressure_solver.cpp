#include "solver/gas/pressure_solver.hpp"

#include <algorithm>
#include <stdexcept>

namespace cfddem::gas {

PressureSolver::PressureSolver(const Index3& cells, PressureSolverKind kind, Real tolerance, bool reuse_factorisation)
    : kind_(kind), reuse_(reuse_factorisation), tolerance_(tolerance), ldlt_(cells) {}

int PressureSolver::solve(const RowMatrix& matrix, const Vector& rhs, Vector& x, int threads) {
  return solve(matrix, rhs, x, threads, tolerance_);
}

int PressureSolver::solve(const RowMatrix& matrix, const Vector& rhs, Vector& x, int threads, Real tolerance) {
  cg_ic_.setTolerance(tolerance);
  cg_diag_.setTolerance(tolerance);
  cg_reused_.setTolerance(tolerance);
  switch (kind_) {
    case PressureSolverKind::conjugate_gradient_diagonal:
      cg_diag_.setMaxIterations(static_cast<Eigen::Index>(4 * matrix.rows() + 100));
      cg_diag_.compute(matrix);
      x = cg_diag_.solveWithGuess(rhs, x);
      return static_cast<int>(cg_diag_.iterations());
    case PressureSolverKind::conjugate_gradient_ic:
      // The matrix is symmetric, so its CSR arrays read as CSC are the same matrix.
      column_copy_ = matrix;
      cg_ic_.setMaxIterations(static_cast<Eigen::Index>(matrix.rows() + 100));
      cg_ic_.compute(column_copy_);
      if (cg_ic_.info() != Eigen::Success) throw std::runtime_error("incomplete Cholesky of p' failed");
      x = cg_ic_.solveWithGuess(rhs, x);
      return static_cast<int>(cg_ic_.iterations());
    case PressureSolverKind::simplicial_ldlt: {
      if (!reuse_ || !factorised_) return factorise_and_solve(matrix, rhs, x, threads);
      // The factors of an earlier, nearby matrix: CG converges in a few iterations, more as the
      // matrix drifts. The factors are refreshed from this matrix once the iterations beyond those
      // the first solve on them took have cost, by the factors' work counts, one factorisation:
      // the rule that minimises the mean cost per solve when the iterations grow linearly with the
      // drift, k = k_0 + a t (refreshing every T solves costs F / T + S (k_0 + a T / 2) a solve on
      // average, least where S a T^2 / 2 = F); while they do not grow, the factors are kept. A grid
      // whose factors fill (four cells deep: F / S about 50) keeps them longer than a thin one
      // (about 13); the refreshed matrix is the checkpoint's, so a restart continues identically.
      // If CG fails within kMaxReusedIterations, the matrix changed abruptly: refactorise and
      // solve directly.
      constexpr int kMaxReusedIterations = 12;
      cg_reused_.setMaxIterations(kMaxReusedIterations);
      cg_reused_.compute(matrix);
      cg_reused_.preconditioner().attach(&ldlt_);
      const Vector guess = x;
      x = cg_reused_.solveWithGuess(rhs, guess);
      if (cg_reused_.info() == Eigen::Success) {
        const auto iterations = static_cast<int>(cg_reused_.iterations());
        if (tolerance != tolerance_) return iterations;
        if (first_reused_iterations_ < 0) first_reused_iterations_ = iterations;
        extra_iterations_ += std::max(0, iterations - first_reused_iterations_);
        if (kept_factors_have_cost_a_factorisation()) factorise(matrix, threads);
        return iterations;
      }
      x = guess;
      return kMaxReusedIterations + factorise_and_solve(matrix, rhs, x, threads);
    }
  }
  return 0;
}

double PressureSolver::refresh_after_iterations() const noexcept {
  // A CG iteration: one solve with the factors, one product with the matrix (7 multiply-adds a
  // row) and CG's own vector updates and dot products (5 a row).
  constexpr double kIterationWorkPerRow = 12;
  const double iteration_work = ldlt_.solve_work() + kIterationWorkPerRow * static_cast<double>(ldlt_.cell_count());
  return ldlt_.factorisation_work() / iteration_work;
}

bool PressureSolver::kept_factors_have_cost_a_factorisation() const noexcept {
  return static_cast<double>(extra_iterations_) >= refresh_after_iterations();
}

void PressureSolver::factorise(const RowMatrix& matrix, int threads) {
  ldlt_.factorize(matrix, threads);
  first_reused_iterations_ = -1;
  extra_iterations_ = 0;
  factorised_ = true;
  ++refactorisations_;
  if (reuse_) factorised_from_ = matrix;
}

int PressureSolver::factorise_and_solve(const RowMatrix& matrix, const Vector& rhs, Vector& x, int threads) {
  factorise(matrix, threads);
  x = ldlt_.solve(rhs);
  return 1;
}

}  // namespace cfddem::gas
