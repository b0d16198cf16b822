#include "solver/void_fraction/exact_overlap.hpp"

#include <algorithm>
#include <cmath>

#include "solver/void_fraction/sphere_box_overlap.hpp"

namespace cfddem::void_fraction {

namespace {

struct AxisFaces {
  int first_cell;
  int cells;             // m: cells touched along the axis
  core::Real* offsets;   // m + 1 face offsets from the centre
  bool cut_by_wall;
};

// Cells touched along the axis: first index and count.
AxisFaces axis_span(const CellLocator& at, int axis, core::Real c, core::Real r) {
  const int i0 = at.cell(axis, c - r);
  return {i0, at.cell(axis, c + r) - i0 + 1, nullptr, false};
}

// The m + 1 face offsets from the centre, clipped to [-r, r]: the first and last are the
// particle's own extent unless a wall cuts it.
void list_faces(const grid::StructuredGrid& g, int axis, core::Real c, core::Real r, AxisFaces& f, core::Real* offsets) {
  const core::Real lo = g.box().lo[axis], h = g.spacing(axis);
  const int m = f.cells;
  const core::Real lower = lo + f.first_cell * h - c;
  const core::Real upper = lo + (f.first_cell + m) * h - c;
  offsets[0] = std::clamp(lower, -r, r);
  for (int k = 1; k < m; ++k) offsets[k] = std::clamp(lo + (f.first_cell + k) * h - c, -r, r);
  offsets[m] = std::clamp(upper, -r, r);
  f.offsets = offsets;
  f.cut_by_wall = lower > -r || upper < r;
}

// Seed Table 1 (cells at least as large as the particle): each axis is cut by at most one
// interior face, at offset t_a, and by no wall. With the caps C_a = V(x_a > t_a), the
// quadrants Q_ab = V(x_a > t_a, x_b > t_b) and the orthant O, the cells follow by
// inclusion-exclusion (scenarios A, B, C and D of the table). Returns false (nothing
// written) when the particle needs the general corner table.
bool map_table1(const CellLocator& at, const core::Vec3& centre, core::Real r, WeightBuffer& out) {
  const grid::StructuredGrid& g = at.grid();
  int base[3], axes[3], n = 0;
  core::Real t[3];
  for (int a = 0; a < 3; ++a) {
    const core::Real lower = at.scaled(a, centre[a] - r), upper = lower + 2 * r * at.inverse_spacing(a);
    if (!(lower >= 0) || !(upper <= g.cells(a))) return false;  // a wall cuts the particle
    base[a] = static_cast<int>(lower);
    const int top = std::min(static_cast<int>(upper), g.cells(a) - 1);
    if (top > base[a] + 1) return false;
    if (top > base[a]) {
      t[a] = g.face_position(a, top) - centre[a];
      axes[n++] = a;
    }
  }
  const std::size_t first = out.cells.size();
  const std::size_t origin = g.linear(base[0], base[1], base[2]);
  const std::size_t stride[3] = {1, static_cast<std::size_t>(g.cells(0)),
                                 static_cast<std::size_t>(g.cells(0)) * static_cast<std::size_t>(g.cells(1))};
  const core::Real v = sphere_volume(r);
  auto put = [&](std::size_t cell, core::Real volume) {
    if (volume > 0) out.add(cell, volume);
  };
  if (n == 0) {
    put(origin, v);
  } else if (n == 1) {
    const core::Real c = cap_volume(r, t[axes[0]]);
    put(origin, v - c);
    put(origin + stride[axes[0]], c);
  } else if (n == 2) {
    const int a = axes[0], b = axes[1];
    const core::Real ca = cap_volume(r, t[a]), cb = cap_volume(r, t[b]), q = quadrant_volume(r, t[a], t[b]);
    put(origin, v - ca - cb + q);
    put(origin + stride[a], ca - q);
    put(origin + stride[b], cb - q);
    put(origin + stride[a] + stride[b], q);
  } else {
    const core::Real cx = cap_volume(r, t[0]), cy = cap_volume(r, t[1]), cz = cap_volume(r, t[2]);
    const core::Real qxy = quadrant_volume(r, t[0], t[1]), qxz = quadrant_volume(r, t[0], t[2]),
                     qyz = quadrant_volume(r, t[1], t[2]), o = orthant_volume(r, t[0], t[1], t[2]);
    put(origin, v - cx - cy - cz + qxy + qxz + qyz - o);
    put(origin + stride[0], cx - qxy - qxz + o);
    put(origin + stride[1], cy - qxy - qyz + o);
    put(origin + stride[2], cz - qxz - qyz + o);
    put(origin + stride[0] + stride[1], qxy - o);
    put(origin + stride[0] + stride[2], qxz - o);
    put(origin + stride[1] + stride[2], qyz - o);
    put(origin + stride[0] + stride[1] + stride[2], o);
  }
  out.finish_particle(first, 0);
  return true;
}

}  // namespace

void ExactOverlap::map(const CellLocator& at, const core::Vec3& centre, core::Real radius,
                       WeightBuffer& out) const {
  const grid::StructuredGrid& g = at.grid();
  const core::Real r = radius;
  if (map_table1(at, centre, r, out)) return;
  AxisFaces fx = axis_span(at, 0, centre[0], r), fy = axis_span(at, 1, centre[1], r), fz = axis_span(at, 2, centre[2], r);
  const int mx = fx.cells, my = fy.cells, mz = fz.cells;
  const std::size_t nx = mx + 1, ny = my + 1, nz = mz + 1;
  // Face offsets per axis, then the corner table; no allocation once the capacity suffices.
  if (out.scratch.size() < nx + ny + nz + nx * ny * nz) out.scratch.resize(nx + ny + nz + nx * ny * nz);
  core::Real* s = out.scratch.data();
  list_faces(g, 0, centre[0], r, fx, s);
  list_faces(g, 1, centre[1], r, fy, s + nx);
  list_faces(g, 2, centre[2], r, fz, s + nx + ny);
  core::Real* corner = s + nx + ny + nz;  // V(x > tx_i, y > ty_j, z > tz_k), x fastest
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i)
        corner[i + nx * (j + ny * k)] = orthant_volume(r, fx.offsets[i], fy.offsets[j], fz.offsets[k]);

  const std::size_t first = out.cells.size();
  core::Real inside = 0;
  auto node = [&](std::size_t i, std::size_t j, std::size_t k) { return corner[i + nx * (j + ny * k)]; };
  for (int k = 0; k < mz; ++k)
    for (int j = 0; j < my; ++j)
      for (int i = 0; i < mx; ++i) {
        const core::Real v = node(i, j, k) - node(i + 1, j, k) - node(i, j + 1, k) + node(i + 1, j + 1, k) -
                             node(i, j, k + 1) + node(i + 1, j, k + 1) + node(i, j + 1, k + 1) -
                             node(i + 1, j + 1, k + 1);
        if (v <= 0) continue;
        out.add(g.linear(fx.first_cell + i, fy.first_cell + j, fz.first_cell + k), v);
        inside += v;
      }
  const bool walls = fx.cut_by_wall || fy.cut_by_wall || fz.cut_by_wall;
  out.finish_particle(first, walls ? std::max(sphere_volume(r) - inside, core::Real(0)) : core::Real(0));
}

}  // namespace cfddem::void_fraction
