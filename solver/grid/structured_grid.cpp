#include "solver/grid/structured_grid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::grid {

namespace {
constexpr const char* kAxis = "xyz";
}

StructuredGrid::StructuredGrid(const Box& box, const Index3& cells) : box_(box), cells_(cells) {
  for (int a = 0; a < core::kDims; ++a) {
    if (cells[a] < 1) {
      throw core::InputError(fmt::format("grid.cells[{}]", a), std::to_string(cells[a]),
                             fmt::format("must be at least 1 cell along {}", kAxis[a]));
    }
    const Real extent = box.hi[a] - box.lo[a];
    if (!std::isfinite(box.lo[a]) || !std::isfinite(box.hi[a]) || !(extent > 0.0)) {
      throw core::InputError(fmt::format("grid.box.{}", kAxis[a]), fmt::format("[{}, {}]", box.lo[a], box.hi[a]),
                             "must be a finite interval of positive length");
    }
  }
  count_ = static_cast<std::size_t>(cells[0]) * static_cast<std::size_t>(cells[1]) * static_cast<std::size_t>(cells[2]);
  spacing_ = box.extent().cwiseQuotient(Vec3(cells[0], cells[1], cells[2]));
  cell_volume_ = spacing_.prod();
}

Real StructuredGrid::effective_cell_size() const { return std::cbrt(cell_volume_); }

Index3 StructuredGrid::ijk(std::size_t index) const noexcept {
  const auto nx = static_cast<std::size_t>(cells_[0]);
  const auto ny = static_cast<std::size_t>(cells_[1]);
  return {static_cast<int>(index % nx), static_cast<int>((index / nx) % ny), static_cast<int>(index / (nx * ny))};
}

int StructuredGrid::axis_cell(int axis, Real x) const noexcept {
  const auto i = static_cast<int>(std::floor((x - box_.lo[axis]) / spacing_[axis]));
  return std::clamp(i, 0, cells_[axis] - 1);
}

bool StructuredGrid::contains(const Vec3& p) const noexcept {
  return (p.array() >= box_.lo.array()).all() && (p.array() <= box_.hi.array()).all();
}

std::optional<Index3> StructuredGrid::locate(const Vec3& p) const noexcept {
  if (!contains(p)) return std::nullopt;
  return Index3{axis_cell(0, p[0]), axis_cell(1, p[1]), axis_cell(2, p[2])};
}

}  // namespace cfddem::grid
