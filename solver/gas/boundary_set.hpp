#pragma once
// Boundary conditions on the six sides of the box. The bed is fed through a velocity inlet
// at the bottom (z low), uniform over the whole floor or through a window of it (the slot of a
// spouted bed), and leaves through a pressure outlet at the top (z high); every other side is a
// wall, no-slip or free-slip (pseudo-2-D front and back walls are often slip). A no-slip wall may
// move tangentially (the lid of a cavity).
#include <array>
#include <optional>

#include "solver/core/types.hpp"
#include "solver/grid/structured_grid.hpp"

namespace cfddem::gas {

using core::Real;
using core::Vec3;

enum class SideKind { no_slip_wall, slip_wall, velocity_inlet, pressure_outlet };

// The part of the inlet side the gas enters by: the rectangle lo <= (x, y) <= hi of the floor, m,
// in the box's coordinates. The rest of the floor is a no-slip wall, which the inlet's own
// tangential condition (u_t = 0) already is, so only the faces' normal velocity tells them apart.
struct InletWindow {
  std::array<Real, 2> lo{}, hi{};
};

struct Side {
  SideKind kind = SideKind::no_slip_wall;
  Vec3 wall_velocity = Vec3::Zero();  // tangential velocity of a no-slip wall
  Real superficial_velocity = 0;      // inlet: U_sf = eps u, normal to the side, into the box, in the window
  std::optional<InletWindow> window;  // inlet: absent, the whole side
  Real pressure = 0;                  // outlet: static pressure at the boundary, Pa
};

// The fraction of the bottom face of floor cell (i, j) inside the inlet's window (1 without one):
// a face the window's edge crosses carries its share, so the inflow is U_sf times the window's
// area on any grid.
Real inlet_face_fraction(const grid::StructuredGrid& grid, const Side& inlet, int i, int j);
// The floor's area, m2 (the faces' area times their count, as every cross-section here is summed).
Real floor_area(const grid::StructuredGrid& grid);
// The area the inlet's gas enters through, m2: floor_area without a window, else the window's inside
// the box.
Real inlet_area(const grid::StructuredGrid& grid, const Side& inlet);

// Sides are numbered 2*axis + (0 low, 1 high); the fluidised bed's are named.
enum BoxSide : int { kLeft = 0, kRight = 1, kFront = 2, kBack = 3, kBottom = 4, kTop = 5 };

struct BoundarySet {
  std::array<Side, 6> sides{};

  const Side& side(int axis, int high) const { return sides[2 * axis + high]; }
  Side& side(int axis, int high) { return sides[2 * axis + high]; }
  // The bed's inlet (bottom) and outlet (top) sides, whatever their kind.
  const Side& bottom() const { return sides[kBottom]; }
  Side& bottom() { return sides[kBottom]; }
  const Side& top() const { return sides[kTop]; }
  Side& top() { return sides[kTop]; }
  bool has_outlet() const { return top().kind == SideKind::pressure_outlet; }
  bool has_inlet() const { return bottom().kind == SideKind::velocity_inlet; }

  // The fluidised bed: inlet U_sf at the bottom, outlet at p_out on top, no-slip side walls,
  // front and back (y) walls slip when `slip_front_back`.
  static BoundarySet fluidised_bed(Real superficial_velocity, bool slip_front_back, Real outlet_pressure = 0);
  // A closed box of no-slip walls.
  static BoundarySet closed_box();
};

// Throws core::InputError naming "gas.boundary.<side>" when an inlet is not at z-lo, an outlet
// not at z-hi, an inlet has no outlet to leave by, a wall velocity is not tangential, a value is
// not finite (an inlet velocity must also be > 0), or a window is not a rectangle (lo < hi).
void validate(const BoundarySet& boundaries);

const char* side_name(int side_index);

}  // namespace cfddem::gas
