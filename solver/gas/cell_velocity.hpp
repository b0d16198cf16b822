#pragma once
// The gas velocity at a cell centre of the staggered grid: each component the mean of the cell's
// two faces along its axis. One definition for the solver's queries and the residuals' scale.
#include <array>

#include "solver/gas/face_layout.hpp"
#include "solver/gas/gas_fields.hpp"

namespace cfddem::gas {

using core::Vec3;

// `layouts` are FaceLayout(cells, 0..2), built once by the caller of a loop.
inline Vec3 cell_centre_velocity(const std::array<FaceLayout, 3>& layouts, const GasFields& f, const Index3& cell) {
  Vec3 v;
  for (int a = 0; a < 3; ++a) {
    Index3 hi = cell;
    ++hi[a];
    v[a] = Real(0.5) * (f.velocity[a][layouts[a].linear(cell)] + f.velocity[a][layouts[a].linear(hi)]);
  }
  return v;
}

inline std::array<FaceLayout, 3> face_layouts(const Index3& cells) {
  return {FaceLayout(cells, 0), FaceLayout(cells, 1), FaceLayout(cells, 2)};
}

}  // namespace cfddem::gas
