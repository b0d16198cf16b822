#include "studies/casemesh/structured_mesh.hpp"

#include <utility>

namespace cfddem::casemesh {

PolyMesh structured_mesh(const std::array<std::vector<double>, 3>& nodes, std::string format) {
  PolyMesh m;
  m.format = std::move(format);
  const auto nx = static_cast<std::int64_t>(nodes[0].size() - 1), ny = static_cast<std::int64_t>(nodes[1].size() - 1),
             nz = static_cast<std::int64_t>(nodes[2].size() - 1);
  const auto point = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  const auto cell = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return i + nx * (j + ny * k); };
  for (std::int64_t k = 0; k <= nz; ++k)
    for (std::int64_t j = 0; j <= ny; ++j)
      for (std::int64_t i = 0; i <= nx; ++i)
        m.points.emplace_back(nodes[0][static_cast<std::size_t>(i)], nodes[1][static_cast<std::size_t>(j)],
                              nodes[2][static_cast<std::size_t>(k)]);
  m.face_offsets.push_back(0);
  const auto add = [&](std::array<std::int64_t, 4> p, bool flip, std::int64_t owner, std::int64_t neighbour) {
    if (flip) std::swap(p[1], p[3]);
    m.face_points.insert(m.face_points.end(), p.begin(), p.end());
    m.face_offsets.push_back(static_cast<std::int64_t>(m.face_points.size()));
    m.owner.push_back(owner);
    if (neighbour >= 0) m.neighbour.push_back(neighbour);
  };
  // The face at the low side of node (i, j, k) normal to each axis, its points ordered so that
  // their right-hand normal points along +axis.
  const auto x_face = [&](auto i, auto j, auto k) {
    return std::array{point(i, j, k), point(i, j + 1, k), point(i, j + 1, k + 1), point(i, j, k + 1)};
  };
  const auto y_face = [&](auto i, auto j, auto k) {
    return std::array{point(i, j, k), point(i, j, k + 1), point(i + 1, j, k + 1), point(i + 1, j, k)};
  };
  const auto z_face = [&](auto i, auto j, auto k) {
    return std::array{point(i, j, k), point(i + 1, j, k), point(i + 1, j + 1, k), point(i, j + 1, k)};
  };
  for (std::int64_t k = 0; k < nz; ++k)
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i) {
        if (i + 1 < nx) add(x_face(i + 1, j, k), false, cell(i, j, k), cell(i + 1, j, k));
        if (j + 1 < ny) add(y_face(i, j + 1, k), false, cell(i, j, k), cell(i, j + 1, k));
        if (k + 1 < nz) add(z_face(i, j, k + 1), false, cell(i, j, k), cell(i, j, k + 1));
      }
  for (std::int64_t k = 0; k < nz; ++k)
    for (std::int64_t j = 0; j < ny; ++j) {
      add(x_face(0, j, k), true, cell(0, j, k), -1);
      add(x_face(nx, j, k), false, cell(nx - 1, j, k), -1);
    }
  for (std::int64_t k = 0; k < nz; ++k)
    for (std::int64_t i = 0; i < nx; ++i) {
      add(y_face(i, 0, k), true, cell(i, 0, k), -1);
      add(y_face(i, ny, k), false, cell(i, ny - 1, k), -1);
    }
  for (std::int64_t j = 0; j < ny; ++j)
    for (std::int64_t i = 0; i < nx; ++i) {
      add(z_face(i, j, 0), true, cell(i, j, 0), -1);
      add(z_face(i, j, nz), false, cell(i, j, nz - 1), -1);
    }
  m.cell_count = static_cast<std::size_t>(nx * ny * nz);
  return m;
}

}  // namespace cfddem::casemesh
