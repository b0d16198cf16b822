#include "solver/gas/pressure_solver.hpp"

#include <stdexcept>

namespace cfddem::gas {

PressureSolver::PressureSolver(const Index3& cells, PressureSolverKind kind, Real tolerance, bool reuse_factorisation)
    : kind_(kind), reuse_(reuse_factorisation), tolerance_(tolerance), ldlt_(cells) {
  cg_ic_.setTolerance(tolerance);
  cg_diag_.setTolerance(tolerance);
  cg_reused_.setTolerance(tolerance);
}

int PressureSolver::solve(const RowMatrix& matrix, const Vector& rhs, Vector& x, int threads) {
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
      // The factors of an earlier, nearby matrix: CG converges in a few iterations. Once it
      // needs more than kRefreshAfterIterations the matrix has drifted, so the factors are
      // refreshed from this matrix for the solves that follow; the saved matrix of the
      // checkpoint is then this one, so a restart continues identically. If CG fails within
      // kMaxReusedIterations, the matrix changed abruptly: refactorise and solve directly.
      // Refreshing early keeps a bubbling bed's solves at 2-3 CG iterations; waiting for CG to fail
      // costs more than the refactorisations saved (measured: reports/generated/coupled/README.md).
      constexpr int kRefreshAfterIterations = 3;
      constexpr int kMaxReusedIterations = 12;
      cg_reused_.setMaxIterations(kMaxReusedIterations);
      cg_reused_.compute(matrix);
      cg_reused_.preconditioner().attach(&ldlt_);
      const Vector guess = x;
      x = cg_reused_.solveWithGuess(rhs, guess);
      if (cg_reused_.info() == Eigen::Success) {
        const auto iterations = static_cast<int>(cg_reused_.iterations());
        if (iterations > kRefreshAfterIterations) factorise(matrix, threads);
        return iterations;
      }
      x = guess;
      return kMaxReusedIterations + factorise_and_solve(matrix, rhs, x, threads);
    }
  }
  return 0;
}

void PressureSolver::factorise(const RowMatrix& matrix, int threads) {
  ldlt_.factorize(matrix, threads);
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
