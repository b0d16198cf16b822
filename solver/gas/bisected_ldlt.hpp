#pragma once
// Sparse LDLT of a 7-point cell matrix, cut once by nested dissection (George 1973, "Nested
// dissection of a regular finite element mesh", SIAM J. Numer. Anal. 10): the middle plane of
// cells across the longest axis separates two halves that do not couple. Each half is ordered by
// AMD with the plane next to the separator last, and factorised and solved on its own thread;
// the separator's dense Schur complement joins them:
//   L = [L_0 0 0; 0 L_1 0; X_0 X_1 L_s], X_b = A_sb L_b^-T D_b^-1,
// and X_b is nonzero only in the columns of the plane next to the separator, so it is a dense
// n_s x n_s block. Each half's arithmetic is the same on one thread or two, so the factors and
// solutions are bitwise the same for any thread count.
#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <array>
#include <vector>

#include "solver/gas/stencil_system.hpp"
#include "solver/gas/unit_triangular_solves.hpp"

namespace cfddem::gas {

class BisectedLdlt {
 public:
  // `cells`: the grid whose cells are the matrix rows, cell (i, j, k) at row i + nx (j + ny k).
  explicit BisectedLdlt(const Index3& cells);

  // Factorises A (symmetric positive definite, both triangles stored, the 7-point pattern of
  // `cells`) on up to two threads. Throws std::runtime_error if A is not positive definite.
  void factorize(const RowMatrix& a, int threads);

  // x = A^-1 b with the last factors, on the threads given to factorize().
  Vector solve(const Vector& b) const;

  // Cells in each half and in the separator (0 where the longest axis has fewer than 3 cells:
  // then half 0 holds every cell).
  std::array<std::size_t, 3> part_sizes() const noexcept;

  // Nonzeros of the two halves' sparse factors L (after factorize()), as memory_estimate models.
  std::size_t factor_nonzeros() const noexcept {
    std::size_t n = 0;
    for (const Half& h : halves_)
      if (!h.cells.empty()) n += static_cast<std::size_t>(h.ldlt.matrixL().nestedExpression().nonZeros());
    return n;
  }

  // The multiply-adds of one factorisation and of one solve with these factors, counted from their
  // pattern by factorize() (the same for every matrix of this pattern, so for a run):
  // the cost model PressureSolver weighs kept factors against a fresh factorisation by. Sparse part
  // as Davis (2006), "Direct Methods for Sparse Linear Systems", SIAM, sec. 4.6: sum over columns of
  // c_j^2 / 2 for the factorisation, 2 nnz(L) for the forward and back solve; the separator's dense
  // blocks as written below (factorize_half, factorize, solve_separator).
  double factorisation_work() const noexcept { return factorisation_work_; }
  double solve_work() const noexcept { return solve_work_; }

  std::size_t cell_count() const noexcept {
    return static_cast<std::size_t>(cells_[0]) * static_cast<std::size_t>(cells_[1]) * static_cast<std::size_t>(cells_[2]);
  }

 private:
  using ColMatrix = Eigen::SparseMatrix<Real, Eigen::ColMajor, int>;
  struct Entry {
    int row, col, source;  // where A's value array holds the entry at (row, col) of a block
  };
  struct Half {
    std::vector<int> cells;  // the cell of each row, in elimination order
    ColMatrix lower;         // lower triangle of A on these cells, in that order
    std::vector<int> lower_source;
    Eigen::SimplicialLDLT<ColMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt;
    UnitTriangularSolves triangles;  // the solves with ldlt's L, from copies in their reading order
    std::vector<Entry> coupling_entries;  // A(separator, plane next to it)
    Eigen::MatrixXd reduced;              // M = L_tt^-1 A_ts (n_s x n_s), L_tt the plane's block of L
    Vector plane_pivots;                  // D on that plane
    mutable Vector work;
  };

  Index3 cells_;
  std::vector<int> separator_;
  std::array<Half, 2> halves_;
  std::vector<Entry> separator_entries_;
  Eigen::LLT<Eigen::MatrixXd> schur_;  // A_ss - sum_b M_b^T D_b^-1 M_b
  std::vector<int> outer_, inner_;     // the pattern the gathers were built for
  int threads_ = 1;
  double factorisation_work_ = 0, solve_work_ = 0;

  void build(const RowMatrix& a);
  void factorize_half(Half& h, const RowMatrix& a, std::size_t plane) const;
  void forward(std::size_t b, const Vector& rhs) const;
  void backward(std::size_t b, Vector& x) const;
  void solve_separator(const Vector& rhs, Vector& x) const;
  void count_work();
};

}  // namespace cfddem::gas
