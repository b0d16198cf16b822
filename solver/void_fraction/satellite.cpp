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

void Satellite::map(const grid::StructuredGrid& g, const core::Vec3& centre, core::Real radius,
                    WeightBuffer& out) const {
  const core::Real piece = sphere_volume(radius) / kPieces;
  const std::size_t first = out.cells.size();
  core::Real outside = 0;
  for (const auto& offset : layout()) {
    const auto cell = g.locate(centre + radius * offset);
    if (!cell) {
      outside += piece;
      continue;
    }
    const std::size_t index = g.linear(*cell);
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
