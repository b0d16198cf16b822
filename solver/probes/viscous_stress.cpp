#include "solver/probes/viscous_stress.hpp"

#include <algorithm>

namespace cfddem::probes {

namespace {

using core::Index3;
using core::Real;
using core::Vec3;

Index3 shifted(Index3 c, int axis, int by) {
  c[axis] += by;
  return c;
}

// d u / d x_axis at c: central inside, one-sided at an end, zero along a single cell.
Vec3 first_derivative(const grid::StructuredGrid& g, const std::vector<Vec3>& u, const Index3& c, int axis) {
  const int n = g.cells(axis);
  if (n < 2) return Vec3::Zero();
  const int lo = std::max(c[axis] - 1, 0), hi = std::min(c[axis] + 1, n - 1);
  return (u[g.linear(shifted(c, axis, hi - c[axis]))] - u[g.linear(shifted(c, axis, lo - c[axis]))]) /
         ((hi - lo) * g.spacing(axis));
}

// d2 u / d x_axis^2 at c from the three cells nearest c along the axis (exact for quadratics).
Vec3 second_derivative(const grid::StructuredGrid& g, const std::vector<Vec3>& u, const Index3& c, int axis) {
  const int n = g.cells(axis);
  if (n < 3) return Vec3::Zero();
  const Index3 mid = shifted(c, axis, std::clamp(c[axis], 1, n - 2) - c[axis]);
  const Real h = g.spacing(axis);
  return (u[g.linear(shifted(mid, axis, -1))] - 2 * u[g.linear(mid)] + u[g.linear(shifted(mid, axis, 1))]) / (h * h);
}

// d2 u / (d x_a d x_b), a != b: the difference along a of the derivatives along b.
Vec3 mixed_derivative(const grid::StructuredGrid& g, const std::vector<Vec3>& u, const Index3& c, int a, int b) {
  const int n = g.cells(a);
  if (n < 2) return Vec3::Zero();
  const int lo = std::max(c[a] - 1, 0), hi = std::min(c[a] + 1, n - 1);
  return (first_derivative(g, u, shifted(c, a, hi - c[a]), b) - first_derivative(g, u, shifted(c, a, lo - c[a]), b)) /
         ((hi - lo) * g.spacing(a));
}

}  // namespace

Vec3 viscous_stress_divergence(const grid::StructuredGrid& g, const std::vector<Vec3>& u, Real mu, const Index3& c) {
  Vec3 laplacian = Vec3::Zero(), grad_div = Vec3::Zero();
  for (int b = 0; b < 3; ++b) laplacian += second_derivative(g, u, c, b);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)  // (grad div u)_a = sum_b d2 u_b / (dx_a dx_b)
      grad_div[a] += (a == b ? second_derivative(g, u, c, a) : mixed_derivative(g, u, c, a, b))[b];
  return mu * (laplacian + grad_div / 3);
}

}  // namespace cfddem::probes
