#pragma once
// The two triangular solves with a unit lower triangular factor L (its strict lower part as
// Eigen's SimplicialLDLT stores it, compressed by columns), each from a copy of L laid out in the
// order the solve reads it, so both stream memory forwards: L y = b row by row from L's rows, and
// L^T x = y from the last column back, from L's columns stored last to first. Each entry of x or
// y is then a sum over one row or column, kept in four partial sums (one chain of dependent
// multiply-adds runs at the adder's latency). Eigen's solveInPlace scatters the forward solve by
// columns and runs the back solve's columns backwards through memory: 1.5 and 1.7 times slower on
// a half of the 41x4x225 grid (reports/generated/gas/pressure_refresh/).
#include <Eigen/SparseCore>
#include <vector>

#include "solver/gas/stencil_system.hpp"

namespace cfddem::gas {

class UnitTriangularSolves {
 public:
  using ColMatrix = Eigen::SparseMatrix<Real, Eigen::ColMajor, int>;

  // Copies L (strictly lower, compressed); called after each factorisation.
  void assign(const ColMatrix& strict_lower);

  void forward(Vector& b) const;   // b <- L^-1 b
  void backward(Vector& y) const;  // y <- L^-T y

 private:
  Eigen::SparseMatrix<Real, Eigen::RowMajor, int> rows_;  // L by rows
  std::vector<int> back_start_, back_row_;                // L's columns, last first, each reversed
  std::vector<Real> back_value_;
};

}  // namespace cfddem::gas
