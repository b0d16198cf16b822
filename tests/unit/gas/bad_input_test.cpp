#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "solver/core/input_error.hpp"
#include "solver/gas/courant_exceeded.hpp"
#include "solver/gas/gas_solver.hpp"

using namespace cfddem;
using namespace cfddem::gas;

namespace {
const grid::StructuredGrid kGrid({{0, 0, 0}, {0.02, 0.008, 0.1}}, {2, 1, 10});
const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string field_of(const std::function<void()>& make) {
  try {
    make();
  } catch (const core::InputError& e) {
    return e.field();
  }
  return "(no error)";
}

void build(const GasProperties& gas, const BoundarySet& bc, const SimpleSettings& s = {}) {
  GasSolver(kGrid, gas, bc, s, Quick{});
}
}  // namespace

TEST_CASE("non-physical fluid properties name their field", "[gas]") {
  const BoundarySet bed = BoundarySet::fluidised_bed(0.9, true);
  GasProperties gas;
  gas.density = 0;
  CHECK(field_of([&] { build(gas, bed); }) == "gas.density");
  gas.density = -1.125;
  CHECK(field_of([&] { build(gas, bed); }) == "gas.density");
  gas = GasProperties{};
  gas.viscosity = kNaN;
  CHECK(field_of([&] { build(gas, bed); }) == "gas.viscosity");
  gas = GasProperties{};
  gas.gravity[2] = std::numeric_limits<double>::infinity();
  CHECK(field_of([&] { build(gas, bed); }) == "gas.gravity");
}

TEST_CASE("inconsistent boundaries name the side", "[gas]") {
  BoundarySet b = BoundarySet::fluidised_bed(0.9, true);
  b.side(0, 0).kind = SideKind::velocity_inlet;
  b.side(0, 0).superficial_velocity = 1;
  CHECK(field_of([&] { build({}, b); }) == "gas.boundary.x_lo");
  b = BoundarySet::fluidised_bed(0.9, true);
  b.side(2, 1).kind = SideKind::no_slip_wall;  // inlet with nowhere to go
  CHECK(field_of([&] { build({}, b); }) == "gas.boundary.z_hi");
  b = BoundarySet::fluidised_bed(-0.5, true);
  CHECK(field_of([&] { build({}, b); }) == "gas.boundary.z_lo.superficial_velocity");
  b = BoundarySet::closed_box();
  b.side(2, 1).wall_velocity = {0, 0, 1};  // a lid moving through itself
  CHECK(field_of([&] { build({}, b); }) == "gas.boundary.z_hi.wall_velocity");
  b = BoundarySet::fluidised_bed(0.9, true);
  b.side(2, 0).kind = SideKind::pressure_outlet;
  CHECK(field_of([&] { build({}, b); }) == "gas.boundary.z_lo");
}

TEST_CASE("a window that is not a rectangle of an inlet names its side", "[gas][inlet]") {
  BoundarySet b = BoundarySet::fluidised_bed(1.0, true);
  b.bottom().window = InletWindow{{0.012, 0}, {0.008, 0.008}};  // lo > hi in x
  CHECK(field_of([&] { build({}, b); }) == "gas.boundary.z_lo.window");
  b.bottom().window = InletWindow{{0.0, 0}, {0.01, kNaN}};
  CHECK(field_of([&] { build({}, b); }) == "gas.boundary.z_lo.window");
  b.bottom().window = InletWindow{{0.03, 0}, {0.05, 0.008}};  // beside the 20 mm floor
  CHECK(field_of([&] { build({}, b); }) == "gas.boundary.z_lo.window");
  b = BoundarySet::fluidised_bed(1.0, true);
  b.top().window = InletWindow{{0, 0}, {0.01, 0.008}};  // an outlet has no window
  CHECK(field_of([&] { build({}, b); }) == "gas.boundary.z_hi.window");
}

TEST_CASE("eps outside the range 0 < eps <= 1 is refused with the cell", "[gas]") {
  GasSolver solver(kGrid, {}, BoundarySet::fluidised_bed(0.9, true), {}, Quick{});
  for (const double bad : {0.0, -0.1, 1.2, kNaN}) {
    std::vector<double> eps(kGrid.cell_count(), 0.5);
    eps[7] = bad;
    CHECK(field_of([&] { solver.set_void_fraction(eps); }) == "gas.void_fraction");
    CHECK(field_of([&] { solver.initialise_void_fraction(eps); }) == "gas.void_fraction");
  }
  CHECK(field_of([&] { solver.set_void_fraction(std::vector<double>(3, 0.5)); }) == "gas.void_fraction");
  CHECK(field_of([&] { solver.set_void_fraction(std::vector<double>(kGrid.cell_count(), 1.0)); }) == "(no error)");
}

TEST_CASE("a time step beyond the Courant guard is refused", "[gas]") {
  GasSolver solver(kGrid, {}, BoundarySet::fluidised_bed(0.9, true), {}, Quick{});
  // Plug flow at 0.9 m/s on dz = 1 cm: C = 90 dt, so the default limit 5 admits dt <= 0.0556 s.
  CHECK(solver.courant_number(0.01) == Approx(0.9));
  CHECK_THROWS_AS(solver.step(0.1), CourantExceeded);
  try {
    solver.step(0.1);
  } catch (const CourantExceeded& e) {
    CHECK(e.courant() == Approx(9.0));
    CHECK(e.limit() == 5.0);
  }
  CHECK(field_of([&] { solver.step(0.0); }) == "gas.time_step");
  CHECK(field_of([&] { solver.step(kNaN); }) == "gas.time_step");
  CHECK(field_of([&] { solver.step(0.01); }) == "(no error)");
}

TEST_CASE("SIMPLE settings out of range and a negative drag coefficient are refused", "[gas]") {
  SimpleSettings s;
  s.velocity_relaxation = 1.5;
  CHECK(field_of([&] { build({}, BoundarySet::fluidised_bed(0.9, true), s); }) == "gas.simple.velocity_relaxation");
  s = SimpleSettings{};
  s.max_iterations = 0;
  CHECK(field_of([&] { build({}, BoundarySet::fluidised_bed(0.9, true), s); }) == "gas.simple.max_iterations");
  s = SimpleSettings{};
  s.intermediate_pressure_tolerance = s.pressure_solver_tolerance / 10;  // tighter than the last solve
  CHECK(field_of([&] { build({}, BoundarySet::fluidised_bed(0.9, true), s); }) ==
        "gas.simple.intermediate_pressure_tolerance");
  s.intermediate_pressure_tolerance = 1;
  CHECK(field_of([&] { build({}, BoundarySet::fluidised_bed(0.9, true), s); }) ==
        "gas.simple.intermediate_pressure_tolerance");
  GasSolver solver(kGrid, {}, BoundarySet::fluidised_bed(0.9, true), {}, Quick{});
  solver.interphase_source().implicit_coefficient[3] = -1;
  CHECK(field_of([&] { solver.step(1e-3); }) == "gas.interphase.implicit_coefficient");
}
