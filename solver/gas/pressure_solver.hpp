#pragma once
// The pressure-correction solve of SIMPLE: a symmetric positive definite 7-point system
// (Dirichlet p' = 0 at the outlet, or one pinned cell in a closed box). Which Eigen solver is
// fastest depends on the grid; cfddem-bench gas --pressure-solver measures each.
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <memory>

#include "solver/core/state_archive.hpp"
#include "solver/gas/factorisation_preconditioner.hpp"
#include "solver/gas/simple_settings.hpp"
#include "solver/gas/stencil_system.hpp"

namespace cfddem::gas {

class PressureSolver {
 public:
  // `cells`: the grid whose cells are the rows (BisectedLdlt cuts it).
  PressureSolver(const Index3& cells, PressureSolverKind kind, Real tolerance, bool reuse_factorisation = false);

  // Solves A x = b. Iterative kinds start from x (the caller's warm start); the LDLT kind
  // analyses the pattern on its first call only and refactorises on every call, on up to
  // `threads` threads. Returns the iterations taken (1 for the direct solve). `tolerance`: the
  // relative residual an iterative solve stops at, looser than the constructor's for the SIMPLE
  // iterations that do not end a step (SimpleSettings::intermediate_pressure_tolerance); absent,
  // the constructor's.
  int solve(const RowMatrix& matrix, const Vector& rhs, Vector& x, int threads = 1);
  int solve(const RowMatrix& matrix, const Vector& rhs, Vector& x, int threads, Real tolerance);

  // How often the LDLT kind factorised (every call unless the factorisation is reused).
  int refactorisations() const noexcept { return refactorisations_; }

  // The LDLT kind with reuse: how many CG iterations on kept factors cost one factorisation by
  // the factors' work counts (after the first solve); the factors are refreshed once the solves on
  // them have taken this many iterations beyond what the first solve on them took.
  double refresh_after_iterations() const noexcept;

  // Checkpoint: a reused factorisation is saved as the matrix it was computed from and
  // recomputed from it on loading (the same factors: LDLT of the same matrix is deterministic).
  void save_state(core::StateWriter& out) const;
  void load_state(core::StateReader& in);

 private:
  using ColMatrix = Eigen::SparseMatrix<Real, Eigen::ColMajor, int>;
  PressureSolverKind kind_;
  bool reuse_;
  Real tolerance_;
  ColMatrix column_copy_;
  Eigen::ConjugateGradient<ColMatrix, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<Real>> cg_ic_;
  Eigen::ConjugateGradient<RowMatrix, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<Real>> cg_diag_;
  BisectedLdlt ldlt_;
  Eigen::ConjugateGradient<RowMatrix, Eigen::Lower | Eigen::Upper, FactorisationPreconditioner> cg_reused_;
  bool factorised_ = false;
  int refactorisations_ = 0;
  // Since the factors were computed: the CG iterations of the first solve on them (-1 before it),
  // and those beyond it that the later solves took; only solves to the constructor's tolerance
  // count, the looser ones take too few iterations to show the drift.
  int first_reused_iterations_ = -1;
  long extra_iterations_ = 0;
  RowMatrix factorised_from_;  // kept only when the factorisation is reused

  bool kept_factors_have_cost_a_factorisation() const noexcept;
  void factorise(const RowMatrix& matrix, int threads);
  int factorise_and_solve(const RowMatrix& matrix, const Vector& rhs, Vector& x, int threads);
};

}  // namespace cfddem::gas
