// An inlet through a window of the floor (the slot of a spouted bed): each floor face carries U_sf
// times the share of its area inside the window, so the inflow is exact on any grid; the rest of
// the floor is a wall.
#include <catch2/catch.hpp>
#include <cmath>

#include "solver/gas/face_layout.hpp"
#include "solver/gas/gas_solver.hpp"

using namespace cfddem;
using namespace cfddem::gas;

namespace {
BoundarySet slot_bed(double velocity, InletWindow window) {
  BoundarySet bc = BoundarySet::fluidised_bed(velocity, true);
  bc.side(0, 0).kind = bc.side(0, 1).kind = SideKind::slip_wall;
  bc.bottom().window = window;
  return bc;
}
}  // namespace

TEST_CASE("each floor face takes the share of its area inside the inlet window", "[gas][inlet]") {
  const grid::StructuredGrid grid({{0, 0, 0}, {0.1, 0.02, 0.2}}, {10, 2, 20});
  Side inlet = BoundarySet::fluidised_bed(1.0, false).bottom();
  CHECK(inlet_face_fraction(grid, inlet, 3, 1) == 1.0);  // no window: the whole floor
  CHECK(inlet_area(grid, inlet) == Approx(0.1 * 0.02).epsilon(1e-15));
  inlet.window = InletWindow{{0.033, 0.005}, {0.067, 0.02}};
  // x: cell 3 spans [0.03, 0.04], 0.7 of it inside; cells 4 and 5 wholly; y: cell 0 half, cell 1 wholly.
  CHECK(inlet_face_fraction(grid, inlet, 3, 0) == Approx(0.7 * 0.5).epsilon(1e-12));
  CHECK(inlet_face_fraction(grid, inlet, 6, 1) == Approx(0.7).epsilon(1e-12));
  CHECK(inlet_face_fraction(grid, inlet, 4, 1) == 1.0);
  CHECK(inlet_face_fraction(grid, inlet, 5, 0) == 0.5);
  CHECK(inlet_face_fraction(grid, inlet, 2, 1) == 0.0);
  CHECK(inlet_face_fraction(grid, inlet, 7, 0) == 0.0);
  double open = 0;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 10; ++i) open += inlet_face_fraction(grid, inlet, i, j) * grid.face_area(2);
  const double window_area = 0.034 * 0.015;
  CHECK(open == Approx(window_area).epsilon(1e-13));
  CHECK(inlet_area(grid, inlet) == Approx(window_area).epsilon(1e-13));
  // A window reaching past the box is cut to the floor.
  inlet.window = InletWindow{{-1, -1}, {0.05, 1}};
  CHECK(inlet_area(grid, inlet) == Approx(0.05 * 0.02).epsilon(1e-13));
}

TEST_CASE("a slot inlet carries U_sf times its area and a centred slot a mirror-symmetric jet", "[gas][inlet]") {
  // A centred slot a fifth of the width, whose edges cut cells (x in [0.035, 0.065] on 10 cells).
  const grid::StructuredGrid grid({{0, 0, 0}, {0.1, 0.01, 0.2}}, {10, 1, 20});
  const double u_slot = 2.0;
  GasSolver solver(grid, GasProperties{}, slot_bed(u_slot, {{0.035, 0}, {0.065, 0.01}}), SimpleSettings{}, Quick{});
  std::vector<double> eps(grid.cell_count(), 0.6);
  solver.initialise_void_fraction(eps);
  StepReport r;
  for (int s = 0; s < 20; ++s) r = solver.step(1e-3);
  REQUIRE(r.converged);
  const double inflow = GasProperties{}.density * u_slot * 0.03 * 0.01;
  CHECK(r.mass_flow.inlet == Approx(inflow).epsilon(1e-12));
  CHECK(r.psi_m < 1e-9);  // eps does not change: what comes in leaves
  // The floor outside the slot is a wall; the faces its edges cut carry their share.
  const FaceLayout z(grid.cells(), 2);
  const auto& w = solver.fields().velocity[2];
  CHECK(w[z.linear({2, 0, 0})] == 0.0);
  CHECK(w[z.linear({7, 0, 0})] == 0.0);
  CHECK(w[z.linear({3, 0, 0})] == Approx(u_slot * 0.5 / 0.6).epsilon(1e-14));
  CHECK(w[z.linear({4, 0, 0})] == Approx(u_slot / 0.6).epsilon(1e-14));
  // Mirror symmetry about x = 0.05, and a jet: faster on the axis than the mean above the slot.
  double asymmetry = 0;
  for (int k = 0; k < 20; ++k)
    for (int i = 0; i < 5; ++i) {
      const Vec3 left = solver.cell_velocity({i, 0, k}), right = solver.cell_velocity({9 - i, 0, k});
      asymmetry = std::max({asymmetry, std::abs(left[2] - right[2]), std::abs(left[0] + right[0])});
    }
  CHECK(asymmetry < 1e-9 * u_slot);
  const double mean = u_slot * 0.3 / 0.6;  // the inflow spread over the width, interstitial
  CHECK(solver.cell_velocity({4, 0, 1})[2] > 1.5 * mean);
  CHECK(solver.cell_velocity({0, 0, 1})[2] < 0.5 * mean);
}

TEST_CASE("a window over the whole floor is the uniform inlet", "[gas][inlet]") {
  const grid::StructuredGrid grid({{0, 0, 0}, {0.03, 0.01, 0.09}}, {3, 1, 9});
  BoundarySet whole = BoundarySet::fluidised_bed(0.7, true);
  BoundarySet windowed = whole;
  windowed.bottom().window = InletWindow{{0, 0}, {0.03, 0.01}};
  GasSolver a(grid, GasProperties{}, whole, SimpleSettings{}, Quick{});
  GasSolver b(grid, GasProperties{}, windowed, SimpleSettings{}, Quick{});
  std::vector<double> eps(grid.cell_count(), 0.5);
  for (std::size_t n = 0; n < eps.size(); ++n) eps[n] = 0.45 + 0.05 * static_cast<double>(n % 4);
  a.initialise_void_fraction(eps);
  b.initialise_void_fraction(eps);
  for (int s = 0; s < 5; ++s) {
    a.step(1e-3);
    b.step(1e-3);
  }
  for (std::size_t n = 0; n < grid.cell_count(); ++n) {
    CHECK((a.cell_velocity(grid.ijk(n)) - b.cell_velocity(grid.ijk(n))).norm() < 1e-12);
    CHECK(a.pressure(grid.ijk(n)) == Approx(b.pressure(grid.ijk(n))).epsilon(1e-12));
  }
}
