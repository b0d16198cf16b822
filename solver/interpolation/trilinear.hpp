#pragma once
// Trilinear interpolation between the 8 cell centres around a point (seed Eq. 11, the
// volume-weighted nodal average). Between the outermost centres and a wall the nearest
// two centres are extrapolated linearly; an axis with one cell is constant along it.
#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/grid/structured_grid.hpp"

namespace cfddem::interpolation {

struct Trilinear {
  static constexpr const char* name = "trilinear";

  template <class T>
  T at(const grid::StructuredGrid& g, const std::vector<T>& field, const core::Vec3& x) const {
    int base[3], nodes[3];
    core::Real t[3];
    for (int a = 0; a < 3; ++a) {
      const int n = g.cells(a);
      nodes[a] = n > 1 ? 2 : 1;
      const core::Real s = (x[a] - g.box().lo[a]) / g.spacing(a) - core::Real(0.5);
      base[a] = n > 1 ? std::clamp(static_cast<int>(std::floor(s)), 0, n - 2) : 0;
      t[a] = n > 1 ? s - base[a] : 0;
    }
    T value = field[g.linear(base[0], base[1], base[2])] * core::Real(0);
    for (int k = 0; k < nodes[2]; ++k)
      for (int j = 0; j < nodes[1]; ++j)
        for (int i = 0; i < nodes[0]; ++i) {
          const core::Real w = (i ? t[0] : 1 - t[0]) * (j ? t[1] : 1 - t[1]) * (k ? t[2] : 1 - t[2]);
          value += w * field[g.linear(base[0] + i, base[1] + j, base[2] + k)];
        }
    return value;
  }
};

}  // namespace cfddem::interpolation
