#pragma once
// Fluid values at particle positions: the scheme is chosen once per call (std::visit)
// and the loop over points runs typed on it (solver/README.md section 9), shared among
// the OpenMP threads (each point is independent, so any thread count gives the same values).
#include <array>
#include <type_traits>
#include <variant>
#include <vector>

#include "solver/interpolation/cell_gradient.hpp"
#include "solver/interpolation/trilinear.hpp"

namespace cfddem::interpolation {

using Scheme = std::variant<CellGradient, Trilinear>;

namespace detail {

// CellGradient at more points than there are cells: each cell's three Green-Gauss derivatives
// computed once, not once per point in it. The same operations in the same order as
// CellGradient::at, so the same values.
template <class T>
void interpolate_from_cell_derivatives(const grid::StructuredGrid& g, const std::vector<T>& field,
                                       const std::vector<Vec3>& points, std::vector<T>& out) {
  // Kept between calls (no allocation per step); named here, as inside the parallel loops
  // thread_local would name each thread's own.
  thread_local std::vector<std::array<T, 3>> kept;
  std::vector<std::array<T, 3>>& derivatives = kept;
  const auto cells = static_cast<long>(g.cell_count());
  derivatives.resize(g.cell_count());
#pragma omp parallel for schedule(static)
  for (long c = 0; c < cells; ++c) {
    const auto n = static_cast<std::size_t>(c);
    const Index3 cell = g.ijk(n);
    for (int a = 0; a < 3; ++a) derivatives[n][static_cast<std::size_t>(a)] = green_gauss_derivative(g, field, cell, a);
  }
  const auto n = static_cast<long>(points.size());
#pragma omp parallel for schedule(static)
  for (long p = 0; p < n; ++p) {
    const Vec3& x = points[static_cast<std::size_t>(p)];
    const Index3 cell{g.axis_cell(0, x[0]), g.axis_cell(1, x[1]), g.axis_cell(2, x[2])};
    const Vec3 dx = x - g.cell_centre(cell);
    const std::size_t c = g.linear(cell);
    T value = field[c];
    for (int a = 0; a < 3; ++a) value = add_gradient_step(value, dx[a], derivatives[c][static_cast<std::size_t>(a)]);
    out[static_cast<std::size_t>(p)] = value;
  }
}

}  // namespace detail

// out[p] = field interpolated at points[p]; T is Real or Vec3 (a cell-centred field).
template <class T>
void interpolate(const Scheme& scheme, const grid::StructuredGrid& g, const std::vector<T>& field,
                 const std::vector<Vec3>& points, std::vector<T>& out) {
  out.resize(points.size());
  std::visit(
      [&](const auto& typed) {
        if constexpr (std::is_same_v<std::decay_t<decltype(typed)>, CellGradient>) {
          if (points.size() > g.cell_count()) return detail::interpolate_from_cell_derivatives(g, field, points, out);
        }
        const auto n = static_cast<long>(points.size());
#pragma omp parallel for schedule(static)
        for (long p = 0; p < n; ++p) {
          const auto q = static_cast<std::size_t>(p);
          out[q] = typed.at(g, field, points[q]);
        }
      },
      scheme);
}

}  // namespace cfddem::interpolation
