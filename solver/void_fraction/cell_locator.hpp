#pragma once
// Point location on the grid for the per-particle loops: StructuredGrid::axis_cell's rule
// (floor, clamped; a point on an interior face belongs to the cell above) inlined, with
// floor done by truncation (std::floor is a library call on baseline x86-64).
#include <algorithm>
#include <cstddef>

#include "solver/grid/structured_grid.hpp"

namespace cfddem::void_fraction {

class CellLocator {
 public:
  explicit CellLocator(const grid::StructuredGrid& g) : grid_(g) {
    for (int a = 0; a < 3; ++a) inverse_spacing_[a] = 1 / g.spacing(a);
  }

  const grid::StructuredGrid& grid() const noexcept { return grid_; }

  int cell(int axis, core::Real x) const noexcept {
    const int n = grid_.cells(axis);
    const core::Real scaled = std::clamp((x - grid_.box().lo[axis]) / grid_.spacing(axis), core::Real(-1), core::Real(n));
    int i = static_cast<int>(scaled);
    if (scaled < i) --i;
    return std::clamp(i, 0, n - 1);
  }
  // The holding cell's linear index, or nothing outside the closed box.
  bool locate(const core::Vec3& p, std::size_t& index) const noexcept {
    const grid::Box& b = grid_.box();
    if (!((p.array() >= b.lo.array()).all() && (p.array() <= b.hi.array()).all())) return false;
    index = grid_.linear(cell(0, p[0]), cell(1, p[1]), cell(2, p[2]));
    return true;
  }
  std::size_t holding_cell(const core::Vec3& p) const noexcept {
    return grid_.linear(cell(0, p[0]), cell(1, p[1]), cell(2, p[2]));
  }
  // (x - lo) / h by a multiplication, for geometry where a last-bit difference on a face
  // does not matter (the exact method: a face touching a particle cuts off zero volume).
  core::Real scaled(int axis, core::Real x) const noexcept {
    return (x - grid_.box().lo[axis]) * inverse_spacing_[axis];
  }
  core::Real inverse_spacing(int axis) const noexcept { return inverse_spacing_[axis]; }

 private:
  const grid::StructuredGrid& grid_;
  core::Real inverse_spacing_[3];
};

}  // namespace cfddem::void_fraction
