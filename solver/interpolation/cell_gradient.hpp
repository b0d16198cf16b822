#pragma once
// Seed Eq. 12: phi_p = phi_c + (x_p - x_c) . grad phi_c, with the Green-Gauss gradient
// of the holding cell, grad phi_c = sum_f phi_f A_f / dV_c (face values of face_stencil).
// On a uniform grid the gradient is the central difference, so the point value is exact
// for linear fields and second-order accurate for smooth ones.
#include <cmath>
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

// value + dx . (d_0, d_1, d_2), the derivatives added along x, y, z in turn. Contracted explicitly
// where the machine has a fused multiply-add, so that every caller rounds alike whatever the
// compiler would fuse in its context (interpolate's per-cell path gives CellGradient::at's bytes).
inline Real add_gradient_step(Real value, Real dx, Real derivative) {
#ifdef FP_FAST_FMA
  return std::fma(dx, derivative, value);
#else
  return value + dx * derivative;
#endif
}
inline Vec3 add_gradient_step(const Vec3& value, Real dx, const Vec3& derivative) {
  return {add_gradient_step(value[0], dx, derivative[0]), add_gradient_step(value[1], dx, derivative[1]),
          add_gradient_step(value[2], dx, derivative[2])};
}

struct CellGradient {
  static constexpr const char* name = "cell_gradient";

  template <class T>
  T at(const grid::StructuredGrid& g, const std::vector<T>& field, const Vec3& x) const {
    const Index3 cell{g.axis_cell(0, x[0]), g.axis_cell(1, x[1]), g.axis_cell(2, x[2])};
    const Vec3 dx = x - g.cell_centre(cell);
    T value = field[g.linear(cell)];
    for (int a = 0; a < 3; ++a) value = add_gradient_step(value, dx[a], green_gauss_derivative(g, field, cell, a));
    return value;
  }
};

}  // namespace cfddem::interpolation
