#include "solver/gas/memory_estimate.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace cfddem::gas {

namespace {
// Per cell, from the resident sizes of `cfddem run` (small bed's domain, 1 thread) less the factors.
// The whole estimate is then 1.3 and 1.45 times what was measured at 40x10x120 and 80x20x240
// (163 MB and 2.78 GB): it errs on the side of refusing.
constexpr double kFieldBytesPerCell = 2200;
constexpr double kFillPerPlaneCell = 0.42;  // BisectedLdlt on six bed-shaped grids: 0.33-0.47 (memory_estimate_test)
constexpr double kBytesPerFactorNonzero = 36;  // Eigen's L and UnitTriangularSolves' two copies: a double and an int index each
constexpr double kDenseBlocks = 4;             // the two halves' reduced blocks, the Schur complement and its LLT

std::array<double, 3> sorted_counts(const core::Index3& cells) {
  std::array<double, 3> c{static_cast<double>(cells[0]), static_cast<double>(cells[1]), static_cast<double>(cells[2])};
  std::sort(c.begin(), c.end());
  return c;
}
}  // namespace

double estimated_factor_nonzeros(const core::Index3& cells) {
  const auto c = sorted_counts(cells);
  // BisectedLdlt cuts the longest axis in its middle: each half has half of it.
  std::array<double, 3> half{c[0], c[1], c[2] >= 3 ? std::floor(c[2] / 2) : c[2]};
  std::sort(half.begin(), half.end());
  const double halves = c[2] >= 3 ? 2 : 1;
  return halves * half[0] * half[1] * half[2] * kFillPerPlaneCell * half[0] * half[1];
}

MemoryEstimate estimated_memory(const core::Index3& cells, PressureSolverKind kind) {
  const auto c = sorted_counts(cells);
  MemoryEstimate m;
  m.fields_bytes = kFieldBytesPerCell * c[0] * c[1] * c[2];
  if (kind == PressureSolverKind::simplicial_ldlt) {
    const double separator = c[2] >= 3 ? c[0] * c[1] : 0;
    m.factor_bytes = kBytesPerFactorNonzero * estimated_factor_nonzeros(cells) + kDenseBlocks * 8 * separator * separator;
  }
  return m;
}

}  // namespace cfddem::gas
