#pragma once
// A structured Cartesian grid over an axis-aligned box: nx, ny, nz cells (any may be 1,
// as in a pseudo-2-D bed with one cell in depth), uniform spacing per axis.
#include <cstddef>
#include <optional>

#include "solver/core/types.hpp"

namespace cfddem::grid {

using core::Index3;
using core::Real;
using core::Vec3;

struct Box {
  Vec3 lo;
  Vec3 hi;
  Vec3 extent() const { return hi - lo; }
  Real volume() const { return extent().prod(); }
};

class StructuredGrid {
 public:
  // Throws core::InputError naming "grid.cells" or "grid.box" for a zero cell count or
  // a non-positive or non-finite extent.
  StructuredGrid(const Box& box, const Index3& cells);

  const Box& box() const noexcept { return box_; }
  const Index3& cells() const noexcept { return cells_; }
  int cells(int axis) const noexcept { return cells_[axis]; }
  std::size_t cell_count() const noexcept { return count_; }
  const Vec3& spacing() const noexcept { return spacing_; }
  Real spacing(int axis) const noexcept { return spacing_[axis]; }
  Real cell_volume() const noexcept { return cell_volume_; }
  // S_c = (dx dy dz)^(1/3), seed Eq. 14.
  Real effective_cell_size() const;
  // Area of a face whose normal is `axis`.
  Real face_area(int axis) const noexcept { return cell_volume_ / spacing_[axis]; }

  // x runs fastest: index = i + nx (j + ny k).
  std::size_t linear(int i, int j, int k) const noexcept {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(cells_[0]) *
                                             (static_cast<std::size_t>(j) + static_cast<std::size_t>(cells_[1]) * k);
  }
  std::size_t linear(const Index3& c) const noexcept { return linear(c[0], c[1], c[2]); }
  Index3 ijk(std::size_t index) const noexcept;

  // Coordinate of face `index` (0..n) along `axis`.
  Real face_position(int axis, int index) const noexcept { return box_.lo[axis] + index * spacing_[axis]; }
  Real centre_position(int axis, int index) const noexcept {
    return box_.lo[axis] + (index + Real(0.5)) * spacing_[axis];
  }
  Vec3 cell_centre(const Index3& c) const noexcept {
    return {centre_position(0, c[0]), centre_position(1, c[1]), centre_position(2, c[2])};
  }

  // Cell index along `axis` of coordinate x, clamped to [0, n-1]; a point on an
  // interior face belongs to the cell above it, a point on the upper wall to the last cell.
  int axis_cell(int axis, Real x) const noexcept;
  bool contains(const Vec3& p) const noexcept;
  // The cell holding p (closed box), or nothing when p is outside the box.
  std::optional<Index3> locate(const Vec3& p) const noexcept;

 private:
  Box box_;
  Index3 cells_;
  std::size_t count_;
  Vec3 spacing_;
  Real cell_volume_;
};

}  // namespace cfddem::grid
