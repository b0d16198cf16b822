#include "solver/gas/boundary_set.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "solver/core/input_error.hpp"

namespace cfddem::gas {

namespace {
const char* const kSideNames[6] = {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};
const char* const kKindNames[4] = {"no_slip_wall", "slip_wall", "velocity_inlet", "pressure_outlet"};

std::string field(int s) { return std::string("gas.boundary.") + kSideNames[s]; }
}  // namespace

const char* side_name(int side_index) { return kSideNames[side_index]; }

namespace {
// The length of [a0, a1] inside [b0, b1].
Real overlap(Real a0, Real a1, Real b0, Real b1) { return std::max(Real(0), std::min(a1, b1) - std::max(a0, b0)); }
}  // namespace

Real inlet_face_fraction(const grid::StructuredGrid& grid, const Side& inlet, int i, int j) {
  if (!inlet.window) return 1;
  const InletWindow& w = *inlet.window;
  const core::Index3 q{i, j, 0};
  Real fraction = 1;
  for (int a = 0; a < 2; ++a) {
    const Real lo = grid.face_position(a, q[a]), hi = grid.face_position(a, q[a] + 1);
    if (lo >= w.hi[a] || hi <= w.lo[a]) return 0;
    if (lo < w.lo[a] || hi > w.hi[a]) fraction *= overlap(lo, hi, w.lo[a], w.hi[a]) / (hi - lo);  // else wholly inside: 1
  }
  return fraction;
}

Real floor_area(const grid::StructuredGrid& grid) {
  return grid.face_area(2) * static_cast<Real>(grid.cells(0) * grid.cells(1));
}

Real inlet_area(const grid::StructuredGrid& grid, const Side& inlet) {
  if (!inlet.window) return floor_area(grid);
  const grid::Box& box = grid.box();
  Real area = 1;
  for (int a = 0; a < 2; ++a) area *= overlap(box.lo[a], box.hi[a], inlet.window->lo[a], inlet.window->hi[a]);
  return area;
}

BoundarySet BoundarySet::fluidised_bed(Real superficial_velocity, bool slip_front_back, Real outlet_pressure) {
  BoundarySet b;
  b.bottom().kind = SideKind::velocity_inlet;
  b.bottom().superficial_velocity = superficial_velocity;
  b.top().kind = SideKind::pressure_outlet;
  b.top().pressure = outlet_pressure;
  if (slip_front_back) b.sides[kFront].kind = b.sides[kBack].kind = SideKind::slip_wall;
  return b;
}

BoundarySet BoundarySet::closed_box() { return BoundarySet{}; }

void validate(const BoundarySet& b) {
  for (int s = 0; s < 6; ++s) {
    const Side& side = b.sides[s];
    const int axis = s / 2;
    const auto kind = kKindNames[static_cast<int>(side.kind)];
    if (side.kind == SideKind::velocity_inlet && s != kBottom)
      throw core::InputError(field(s), kind, "an inlet is supported only at the bottom (z_lo)");
    if (side.kind == SideKind::pressure_outlet && s != kTop)
      throw core::InputError(field(s), kind, "an outlet is supported only at the top (z_hi)");
    if (!side.wall_velocity.allFinite() || std::abs(side.wall_velocity[axis]) > 0)
      throw core::InputError(field(s) + ".wall_velocity", fmt::format("{}", side.wall_velocity[axis]),
                             "a wall may move only tangentially (normal component 0, all finite)");
    if (side.kind != SideKind::no_slip_wall && side.wall_velocity.squaredNorm() > 0)
      throw core::InputError(field(s) + ".wall_velocity", kind, "only a no-slip wall can drive the gas");
    if (side.kind == SideKind::velocity_inlet &&
        !(std::isfinite(side.superficial_velocity) && side.superficial_velocity > 0))
      throw core::InputError(field(s) + ".superficial_velocity", fmt::format("{}", side.superficial_velocity),
                             "must be a finite velocity > 0 m/s into the box");
    if (side.window) {
      const InletWindow& w = *side.window;
      if (side.kind != SideKind::velocity_inlet)
        throw core::InputError(field(s) + ".window", kind, "only an inlet has a window");
      for (int a = 0; a < 2; ++a)
        if (!(std::isfinite(w.lo[a]) && std::isfinite(w.hi[a]) && w.lo[a] < w.hi[a]))
          throw core::InputError(field(s) + ".window", fmt::format("[{}, {}] along {}", w.lo[a], w.hi[a], "xy"[a]),
                                 "must be finite with lo < hi");
    }
    if (!std::isfinite(side.pressure))
      throw core::InputError(field(s) + ".pressure", fmt::format("{}", side.pressure), "must be finite");
  }
  if (b.has_inlet() && !b.has_outlet())
    throw core::InputError(field(kTop), kKindNames[static_cast<int>(b.top().kind)],
                           "an inlet needs a pressure outlet at the top for the gas to leave by");
}

}  // namespace cfddem::gas
