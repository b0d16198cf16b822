#pragma once
// The staggered (MAC) layout of one velocity component: the normal velocity u_a lives on the
// faces normal to axis a, so the layout has n_a + 1 nodes along a and n_b along the others.
// x runs fastest, as in the cell layout of StructuredGrid.
#include <cstddef>

#include "solver/core/types.hpp"

namespace cfddem::gas {

using core::Index3;

struct FaceLayout {
  FaceLayout(const Index3& cells, int axis);

  int axis;
  Index3 dims;
  std::size_t size;
  std::size_t stride[3];

  std::size_t linear(const Index3& q) const noexcept { return q[0] + stride[1] * q[1] + stride[2] * q[2]; }
  bool inside(int b, int index) const noexcept { return index >= 0 && index < dims[b]; }
};

// Linear index of a cell (x fastest) in a box of `cells`.
inline std::size_t cell_linear(const Index3& cells, const Index3& q) noexcept {
  return static_cast<std::size_t>(q[0]) +
         static_cast<std::size_t>(cells[0]) *
             (static_cast<std::size_t>(q[1]) + static_cast<std::size_t>(cells[1]) * q[2]);
}

}  // namespace cfddem::gas
