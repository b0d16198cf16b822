#include "solver/gas/stencil_system.hpp"

#include <algorithm>

#include "solver/gas/parallel_loop.hpp"

namespace cfddem::gas {

StencilSystem::StencilSystem(const Index3& dims) : dims_(dims) {
  const std::size_t n = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  diagonal.assign(n, 0.0);
  for (auto& a : neighbour) a.assign(n, 0.0);
  rhs = Vector::Zero(static_cast<Eigen::Index>(n));
  diagonal_slot_.assign(n, -1);
  for (auto& s : neighbour_slot_) s.assign(n, -1);

  const std::size_t stride[3] = {1, static_cast<std::size_t>(dims[0]), static_cast<std::size_t>(dims[0]) * dims[1]};
  std::vector<Eigen::Triplet<Real, int>> entries;
  entries.reserve(7 * n);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const int q[3] = {i, j, k};
        const auto row = static_cast<int>(i + stride[1] * j + stride[2] * k);
        entries.emplace_back(row, row, 1.0);
        for (int b = 0; b < 3; ++b)
          for (int high = 0; high < 2; ++high) {
            const int next = q[b] + (high ? 1 : -1);
            if (next < 0 || next >= dims[b]) continue;
            const auto col = static_cast<int>(row + (high ? 1 : -1) * static_cast<long>(stride[b]));
            entries.emplace_back(row, col, 1.0);
          }
      }
  matrix_.resize(static_cast<int>(n), static_cast<int>(n));
  matrix_.setFromTriplets(entries.begin(), entries.end());
  matrix_.makeCompressed();
  // Remember where each coefficient lives in the CSR value array.
  const auto slot = [&](int row, int col) {
    const int* first = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[row];
    const int* last = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[row + 1];
    return static_cast<int>(std::lower_bound(first, last, col) - matrix_.innerIndexPtr());
  };
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const int q[3] = {i, j, k};
        const auto row = static_cast<int>(i + stride[1] * j + stride[2] * k);
        diagonal_slot_[row] = slot(row, row);
        for (int b = 0; b < 3; ++b)
          for (int high = 0; high < 2; ++high) {
            const int next = q[b] + (high ? 1 : -1);
            if (next < 0 || next >= dims[b]) continue;
            const auto col = static_cast<int>(row + (high ? 1 : -1) * static_cast<long>(stride[b]));
            neighbour_slot_[2 * b + high][row] = slot(row, col);
          }
      }
}

const RowMatrix& StencilSystem::matrix() {
  Real* values = matrix_.valuePtr();
  const auto n = static_cast<long>(size());
#pragma omp parallel for schedule(static) if (n >= kParallelMinimumNodes)
  for (long row = 0; row < n; ++row) {
    values[diagonal_slot_[row]] = diagonal[row];
    for (int s = 0; s < 6; ++s)
      if (neighbour_slot_[s][row] >= 0) values[neighbour_slot_[s][row]] = -neighbour[s][row];
  }
  return matrix_;
}

int StencilSystem::solve_bicgstab(Real tolerance, Vector& x) {
  // Solve for the increment so that the tolerance is relative to the residual of the current
  // iterate, not to |b|: near convergence |b| stays large while the residual vanishes.
  const RowMatrix& a = matrix();
  const Vector residual = rhs - a * x;
  if (residual.squaredNorm() == 0) return 0;
  bicgstab_.setTolerance(tolerance);
  bicgstab_.setMaxIterations(std::max<int>(200, static_cast<int>(size()) / 4));
  bicgstab_.compute(a);
  x += bicgstab_.solve(residual);
  return static_cast<int>(bicgstab_.iterations());
}

}  // namespace cfddem::gas
