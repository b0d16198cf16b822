#include "solver/gas/unit_triangular_solves.hpp"

#include <stdexcept>

namespace cfddem::gas {

namespace {
// sum over p in [begin, end) of value[p] * x[index[p]], in four partial sums.
inline Real gathered_dot(const Real* value, const int* index, int begin, int end, const Real* x) {
  Real s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  int p = begin;
  for (; p + 4 <= end; p += 4) {
    s0 += value[p] * x[index[p]];
    s1 += value[p + 1] * x[index[p + 1]];
    s2 += value[p + 2] * x[index[p + 2]];
    s3 += value[p + 3] * x[index[p + 3]];
  }
  for (; p < end; ++p) s0 += value[p] * x[index[p]];
  return (s0 + s1) + (s2 + s3);
}
}  // namespace

void UnitTriangularSolves::assign(const ColMatrix& l) {
  if (!l.isCompressed() || l.rows() != l.cols())
    throw std::logic_error("UnitTriangularSolves: L must be square and compressed");
  rows_ = l;
  rows_.makeCompressed();
  const auto n = static_cast<int>(l.outerSize());
  const int* start = l.outerIndexPtr();
  back_start_.resize(static_cast<std::size_t>(n) + 1);
  back_row_.resize(static_cast<std::size_t>(l.nonZeros()));
  back_value_.resize(static_cast<std::size_t>(l.nonZeros()));
  std::size_t q = 0;
  for (int j = n - 1; j >= 0; --j) {
    back_start_[static_cast<std::size_t>(n - 1 - j)] = static_cast<int>(q);
    for (int p = start[j + 1] - 1; p >= start[j]; --p, ++q) {
      if (l.innerIndexPtr()[p] <= j) throw std::logic_error("UnitTriangularSolves: L must be strictly lower");
      back_row_[q] = l.innerIndexPtr()[p];
      back_value_[q] = l.valuePtr()[p];
    }
  }
  back_start_[static_cast<std::size_t>(n)] = static_cast<int>(q);
}

void UnitTriangularSolves::forward(Vector& b) const {
  const int* start = rows_.outerIndexPtr();
  Real* x = b.data();
  for (Eigen::Index i = 0; i < rows_.outerSize(); ++i)
    x[i] -= gathered_dot(rows_.valuePtr(), rows_.innerIndexPtr(), start[i], start[i + 1], x);
}

void UnitTriangularSolves::backward(Vector& y) const {
  const auto n = static_cast<Eigen::Index>(back_start_.size()) - 1;
  Real* x = y.data();
  for (Eigen::Index c = 0; c < n; ++c)
    x[n - 1 - c] -= gathered_dot(back_value_.data(), back_row_.data(), back_start_[static_cast<std::size_t>(c)],
                                 back_start_[static_cast<std::size_t>(c) + 1], x);
}

}  // namespace cfddem::gas
