#include "solver/void_fraction/satellite.hpp"

#include <cmath>

#include "solver/void_fraction/sphere_box_overlap.hpp"

namespace cfddem::void_fraction {

namespace {

std::array<core::Vec3, Satellite::kPieces> build_layout() {
  std::array<core::Vec3, Satellite::kPieces> points;
  const core::Real r1 = std::cbrt(1.0 / 29.0), r2 = std::cbrt(15.0 / 29.0);
  const core::Real radii[2] = {std::cbrt((r1 * r1 * r1 + r2 * r2 * r2) / 2), std::cbrt((r2 * r2 * r2 + 1.0) / 2)};
  std::array<core::Vec3, 14> directions;
  int n = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      core::Vec3 d = core::Vec3::Zero();
      d[axis] = sign;
      directions[n++] = d;
    }
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) directions[n++] = core::Vec3(sx, sy, sz).normalized();
  points[0] = core::Vec3::Zero();
  int p = 1;
  for (core::Real shell : radii)
    for (const auto& d : directions) points[p++] = shell * d;
  return points;
}

}  // namespace

const std::array<core::Vec3, Satellite::kPieces>& Satellite::layout() {
  static const auto points = build_layout();
  return points;
}

namespace {

// Cells at least as large as the particle and no wall crossed: each axis is cut by at most
// one face, so a point's cell is the base cell plus one step per axis where it lies beyond
// that face; the pieces are counted per step pattern (8 possible cells) without searching.
bool map_without_walls(const CellLocator& at, const core::Vec3& centre, core::Real radius, core::Real piece,
                       WeightBuffer& out) {
  const grid::StructuredGrid& g = at.grid();
  int base[3];
  core::Real face[3];
  for (int a = 0; a < 3; ++a) {
    if (centre[a] - radius < g.box().lo[a] || centre[a] + radius > g.box().hi[a]) return false;
    base[a] = at.cell(a, centre[a] - radius);
    const int last = at.cell(a, centre[a] + radius);
    if (last > base[a] + 1) return false;
    face[a] = last > base[a] ? g.face_position(a, last) - centre[a] : 2 * radius;  // beyond every point
  }
  int count[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (const auto& offset : Satellite::layout()) {
    const core::Vec3 d = radius * offset;
    ++count[(d[0] >= face[0] ? 1 : 0) | (d[1] >= face[1] ? 2 : 0) | (d[2] >= face[2] ? 4 : 0)];
  }
  const std::size_t first = out.cells.size();
  const std::size_t origin = g.linear(base[0], base[1], base[2]);
  const std::size_t stride[3] = {1, static_cast<std::size_t>(g.cells(0)),
                                 static_cast<std::size_t>(g.cells(0)) * static_cast<std::size_t>(g.cells(1))};
  for (int code = 0; code < 8; ++code) {
    if (count[code] == 0) continue;
    out.add(origin + ((code & 1) ? stride[0] : 0) + ((code & 2) ? stride[1] : 0) + ((code & 4) ? stride[2] : 0),
            count[code] * piece);
  }
  out.finish_particle(first, 0);
  return true;
}

}  // namespace

void Satellite::map(const CellLocator& at, const core::Vec3& centre, core::Real radius, WeightBuffer& out) const {
  const core::Real piece = sphere_volume(radius) / kPieces;
  if (map_without_walls(at, centre, radius, piece, out)) return;
  const std::size_t first = out.cells.size();
  core::Real outside = 0;
  for (const auto& offset : layout()) {
    std::size_t index;
    if (!at.locate(centre + radius * offset, index)) {
      outside += piece;
      continue;
    }
    std::size_t e = first;
    while (e < out.cells.size() && out.cells[e] != index) ++e;
    if (e < out.cells.size()) {
      out.volumes[e] += piece;
    } else {
      out.add(index, piece);
    }
  }
  out.finish_particle(first, outside);
}

}  // namespace cfddem::void_fraction
