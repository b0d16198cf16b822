#pragma once
// A 7-point finite-volume system on a box of nodes: a_P x_P - sum_nb a_nb x_nb = b.
// The sparse pattern is built once (rows never change shape); each assembly only writes the
// coefficients into the preallocated CSR values, so no allocation happens per iteration.
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <array>
#include <vector>

#include "solver/core/types.hpp"

namespace cfddem::gas {

using core::Index3;
using core::Real;

using RowMatrix = Eigen::SparseMatrix<Real, Eigen::RowMajor, int>;
using Vector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;

class StencilSystem {
 public:
  explicit StencilSystem(const Index3& dims);

  std::size_t size() const noexcept { return diagonal.size(); }
  const Index3& dims() const noexcept { return dims_; }

  // Coefficients written by an assembly; neighbour[2*axis + high] couples node n to its
  // neighbour on that side (0 where there is none).
  std::vector<Real> diagonal;
  std::array<std::vector<Real>, 6> neighbour;
  Vector rhs;

  // The matrix with the current coefficients (pattern fixed at construction).
  const RowMatrix& matrix();

  // Improves x with BiCGSTAB + Jacobi until the residual has fallen by `tolerance` from that
  // of x; returns the iterations.
  int solve_bicgstab(Real tolerance, Vector& x);

 private:
  Index3 dims_;
  RowMatrix matrix_;
  std::vector<int> diagonal_slot_;
  std::array<std::vector<int>, 6> neighbour_slot_;
  Eigen::BiCGSTAB<RowMatrix, Eigen::DiagonalPreconditioner<Real>> bicgstab_;
};

}  // namespace cfddem::gas
