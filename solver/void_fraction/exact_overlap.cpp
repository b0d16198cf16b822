#include "solver/void_fraction/exact_overlap.hpp"

#include <algorithm>

#include "solver/void_fraction/sphere_box_overlap.hpp"

namespace cfddem::void_fraction {

namespace {

struct AxisFaces {
  int first_cell;
  int cells;             // m: cells touched along the axis
  core::Real* offsets;   // m + 1 face offsets from the centre
  bool cut_by_wall;
};

int touched_cells(const grid::StructuredGrid& g, int axis, core::Real c, core::Real r) {
  return g.axis_cell(axis, c + r) - g.axis_cell(axis, c - r) + 1;
}

AxisFaces list_faces(const grid::StructuredGrid& g, int axis, core::Real c, core::Real r, core::Real* offsets) {
  const int i0 = g.axis_cell(axis, c - r);
  const int m = g.axis_cell(axis, c + r) - i0 + 1;
  const core::Real lower = g.face_position(axis, i0) - c;
  const core::Real upper = g.face_position(axis, i0 + m) - c;
  offsets[0] = std::clamp(lower, -r, r);
  for (int k = 1; k < m; ++k) offsets[k] = std::clamp(g.face_position(axis, i0 + k) - c, -r, r);
  offsets[m] = std::clamp(upper, -r, r);
  return {i0, m, offsets, lower > -r || upper < r};
}

}  // namespace

void ExactOverlap::map(const grid::StructuredGrid& g, const core::Vec3& centre, core::Real radius,
                       WeightBuffer& out) const {
  const core::Real r = radius;
  const int mx = touched_cells(g, 0, centre[0], r);
  const int my = touched_cells(g, 1, centre[1], r);
  const int mz = touched_cells(g, 2, centre[2], r);
  const std::size_t nx = mx + 1, ny = my + 1, nz = mz + 1;
  out.scratch.resize(nx + ny + nz + nx * ny * nz);  // no allocation once the capacity suffices
  core::Real* s = out.scratch.data();
  const AxisFaces fx = list_faces(g, 0, centre[0], r, s);
  const AxisFaces fy = list_faces(g, 1, centre[1], r, s + nx);
  const AxisFaces fz = list_faces(g, 2, centre[2], r, s + nx + ny);
  core::Real* corner = s + nx + ny + nz;  // V(x > tx_i, y > ty_j, z > tz_k), x fastest
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i)
        corner[i + nx * (j + ny * k)] = orthant_volume(r, fx.offsets[i], fy.offsets[j], fz.offsets[k]);

  const std::size_t first = out.cells.size();
  core::Real inside = 0;
  auto at = [&](std::size_t i, std::size_t j, std::size_t k) { return corner[i + nx * (j + ny * k)]; };
  for (int k = 0; k < mz; ++k)
    for (int j = 0; j < my; ++j)
      for (int i = 0; i < mx; ++i) {
        const core::Real v = at(i, j, k) - at(i + 1, j, k) - at(i, j + 1, k) + at(i + 1, j + 1, k) - at(i, j, k + 1) +
                             at(i + 1, j, k + 1) + at(i, j + 1, k + 1) - at(i + 1, j + 1, k + 1);
        if (v <= 0) continue;
        out.add(g.linear(fx.first_cell + i, fy.first_cell + j, fz.first_cell + k), v);
        inside += v;
      }
  const bool walls = fx.cut_by_wall || fy.cut_by_wall || fz.cut_by_wall;
  out.finish_particle(first, walls ? std::max(sphere_volume(r) - inside, core::Real(0)) : core::Real(0));
}

}  // namespace cfddem::void_fraction
