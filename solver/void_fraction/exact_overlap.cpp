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
// interior face and by no wall. Per cut axis the face lies at distance d_a = |t_a| from the
// centre; the side beyond it is the small one. With the caps C_a = V(x_a > d_a), quadrants
// Q_ab and the orthant O of the small sides, the pieces follow by inclusion-exclusion
// (scenarios A-D of the table), indexed by which sides are small; each cell then takes its
// piece by the sign of t_a, with no branch on the signs (they are unpredictable in a bed).
// Returns false (nothing written) when the particle needs the general corner table.
struct Table1Cuts {
  int axes[3];              // the cut axes, ascending
  int n = 0;
  core::Real d[3];          // distance of the face from the centre, per cut axis
  unsigned small_above[3];  // 1: the cell above the face holds the small side (t >= 0)
  std::size_t stride[3];
};

inline void put(WeightBuffer& out, std::size_t cell, core::Real volume) {
  if (volume > 0) out.add(cell, volume);
}

// One cut axis: pieces [big, small] (bit 0 set = small side).
void put_one(const Table1Cuts& c, core::Real r, core::Real v, std::size_t origin, WeightBuffer& out) {
  const core::Real cap = cap_volume(r, c.d[0]);
  const core::Real piece[2] = {v - cap, cap};
  const std::size_t s = c.stride[c.axes[0]];
  const unsigned f = c.small_above[0] ^ 1u;
  put(out, origin, piece[0 ^ f]);
  put(out, origin + s, piece[1 ^ f]);
}

void put_two(const Table1Cuts& c, core::Real r, core::Real v, std::size_t origin, WeightBuffer& out) {
  const core::Real ca = cap_volume(r, c.d[0]), cb = cap_volume(r, c.d[1]);
  const core::Real q = detail::positive_quadrant(r, c.d[0], c.d[1]);
  const core::Real piece[4] = {v - ca - cb + q, ca - q, cb - q, q};
  const std::size_t sa = c.stride[c.axes[0]], sb = c.stride[c.axes[1]];
  const unsigned fa = c.small_above[0] ^ 1u, fb = (c.small_above[1] ^ 1u) << 1;
  put(out, origin, piece[0 ^ fa ^ fb]);
  put(out, origin + sa, piece[1 ^ fa ^ fb]);
  put(out, origin + sb, piece[2 ^ fa ^ fb]);
  put(out, origin + sa + sb, piece[3 ^ fa ^ fb]);
}

// Out of line: a particle cut by three faces is the rare case (about 7 % at S_c/d_p 2.38),
// and keeping it out leaves the common cases a small frame.
[[gnu::noinline]] void put_three(const Table1Cuts& c, core::Real r, core::Real v, std::size_t origin, WeightBuffer& out) {
  const core::Real* d = c.d;
  const core::Real cx = cap_volume(r, d[0]), cy = cap_volume(r, d[1]), cz = cap_volume(r, d[2]);
  const core::Real qxy = detail::positive_quadrant(r, d[0], d[1]), qxz = detail::positive_quadrant(r, d[0], d[2]),
                   qyz = detail::positive_quadrant(r, d[1], d[2]), o = detail::positive_orthant(r, d[0], d[1], d[2]);
  const core::Real piece[8] = {v - cx - cy - cz + qxy + qxz + qyz - o,
                               cx - qxy - qxz + o,
                               cy - qxy - qyz + o,
                               qxy - o,
                               cz - qxz - qyz + o,
                               qxz - o,
                               qyz - o,
                               o};
  const unsigned f = (c.small_above[0] ^ 1u) | (c.small_above[1] ^ 1u) << 1 | (c.small_above[2] ^ 1u) << 2;
  for (unsigned k = 0; k < 8; ++k) {
    const std::size_t cell = origin + (k & 1u) * c.stride[0] + (k >> 1 & 1u) * c.stride[1] + (k >> 2) * c.stride[2];
    put(out, cell, piece[k ^ f]);
  }
}

[[gnu::always_inline]] inline bool map_table1(const CellLocator& at, const core::Vec3& centre, core::Real r, WeightBuffer& out) {
  const grid::StructuredGrid& g = at.grid();
  Table1Cuts c;
  int base[3];
  for (int a = 0; a < 3; ++a) {
    const core::Real lower = at.scaled(a, centre[a] - r), upper = lower + 2 * r * at.inverse_spacing(a);
    if (!(lower >= 0) || !(upper <= g.cells(a))) return false;  // a wall cuts the particle
    base[a] = static_cast<int>(lower);
    const int top = std::min(static_cast<int>(upper), g.cells(a) - 1);
    if (top > base[a] + 1) return false;
    const core::Real t = g.face_position(a, base[a] + 1) - centre[a];
    c.axes[c.n] = a;
    c.d[c.n] = std::abs(t);
    c.small_above[c.n] = t >= 0;
    c.n += top > base[a];
  }
  c.stride[0] = 1;
  c.stride[1] = static_cast<std::size_t>(g.cells(0));
  c.stride[2] = c.stride[1] * static_cast<std::size_t>(g.cells(1));
  const std::size_t first = out.cells.size();
  const std::size_t origin = g.linear(base[0], base[1], base[2]);
  const core::Real v = sphere_volume(r);
  switch (c.n) {
    case 0: put(out, origin, v); break;
    case 1: put_one(c, r, v, origin, out); break;
    case 2: put_two(c, r, v, origin, out); break;
    default: put_three(c, r, v, origin, out); break;
  }
  out.finish_particle(first, 0);
  return true;
}

// Cells smaller than the particle, or a wall cutting it: the corner table.
[[gnu::noinline]] void map_corner_table(const CellLocator& at, const core::Vec3& centre, core::Real r,
                                        WeightBuffer& out) {
  const grid::StructuredGrid& g = at.grid();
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

}  // namespace

void ExactOverlap::map(const CellLocator& at, const core::Vec3& centre, core::Real radius,
                       WeightBuffer& out) const {
  if (!map_table1(at, centre, radius, out)) map_corner_table(at, centre, radius, out);
}

}  // namespace cfddem::void_fraction
