#pragma once
// Seed Eq. 12: phi_p = phi_c + (x_p - x_c) . grad phi_c, with the Green-Gauss gradient
// of the holding cell, grad phi_c = sum_f phi_f A_f / dV_c (face values of face_stencil).
// On a uniform grid the gradient is the central difference, so the point value is exact
// for linear fields and second-order accurate for smooth ones.
#include <vector>

#include "solver/interpolation/face_stencil.hpp"

namespace cfddem::interpolation {

// Component `axis` of the Green-Gauss gradient of `field` in `cell` (for a vector field,
// the derivative of every component along that axis).
template <class T>
T green_gauss_derivative(const grid::StructuredGrid& g, const std::vector<T>& field, const Index3& cell, int axis) {
  const T flux = (face_value(g, field, cell, axis, 1) - face_value(g, field, cell, axis, 0)) * g.face_area(axis);
  return T(flux / g.cell_volume());
}

struct CellGradient {
  static constexpr const char* name = "cell_gradient";

  template <class T>
  T at(const grid::StructuredGrid& g, const std::vector<T>& field, const Vec3& x) const {
    const Index3 cell{g.axis_cell(0, x[0]), g.axis_cell(1, x[1]), g.axis_cell(2, x[2])};
    const Vec3 dx = x - g.cell_centre(cell);
    T value = field[g.linear(cell)];
    for (int a = 0; a < 3; ++a) value += dx[a] * green_gauss_derivative(g, field, cell, a);
    return value;
  }
};

}  // namespace cfddem::interpolation
