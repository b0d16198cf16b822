#pragma once
// Face values of a cell-centred field on a uniform grid, as Eq. 12 of the seed needs
// them: the arithmetic mean of the two neighbours on an interior face (central
// differencing), linear extrapolation from the two nearest centres on a wall face, and
// the cell value when the axis has a single cell. Linear fields are reproduced exactly.
#include <vector>

#include "solver/grid/structured_grid.hpp"

namespace cfddem::interpolation {

using core::Index3;
using core::Real;
using core::Vec3;

// Value on the lower (side = 0) or upper (side = 1) face of `cell` normal to `axis`.
template <class T>
T face_value(const grid::StructuredGrid& g, const std::vector<T>& field, const Index3& cell, int axis, int side) {
  const int n = g.cells(axis);
  const T here = field[g.linear(cell)];
  if (n == 1) return here;
  Index3 other = cell;
  const bool wall = side == 0 ? cell[axis] == 0 : cell[axis] == n - 1;
  other[axis] += wall ? (side == 0 ? 1 : -1) : (side == 0 ? -1 : 1);
  const T there = field[g.linear(other)];
  return wall ? T(here + Real(0.5) * (here - there)) : T(Real(0.5) * (here + there));
}

}  // namespace cfddem::interpolation
