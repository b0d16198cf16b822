#include <catch2/catch.hpp>
#include <limits>

#include "solver/gas/gas_divergence.hpp"
#include "solver/gas/gas_solver.hpp"

using namespace cfddem;
using namespace cfddem::gas;

namespace {
const grid::StructuredGrid kGrid({{0, 0, 0}, {0.03, 0.008, 0.1}}, {3, 1, 10});
}

TEST_CASE("a NaN force stops the step naming step and field and cell", "[gas]") {
  GasSolver solver(kGrid, {}, BoundarySet::fluidised_bed(0.9, true), {}, Quick{});
  solver.step(1e-3);
  solver.interphase_source().explicit_force[2][kGrid.linear(1, 0, 4)] = std::numeric_limits<double>::quiet_NaN();
  try {
    solver.step(1e-3);
    FAIL("no divergence reported");
  } catch (const GasDivergence& e) {
    CHECK(e.step() == 2);
    CHECK(e.iteration() == 1);
    CHECK(e.field() == "gas.velocity.z");
    // The NaN enters the z-momentum of the faces below and above the cell (faces k = 4, 5).
    CHECK(e.location()[0] == 1);
    CHECK((e.location()[2] == 4 || e.location()[2] == 5));
    CHECK(std::string(e.what()).find("step 2") != std::string::npos);
  }
}

TEST_CASE("a blow-up beyond the velocity limit is a divergence and not an endless loop", "[gas]") {
  SimpleSettings s;
  s.velocity_limit = 5;  // m/s: a 1e5 N/m3 push makes the gas exceed it in the first iteration
  GasSolver solver(kGrid, {}, BoundarySet::fluidised_bed(0.9, true), s, Quick{});
  solver.interphase_source().explicit_force[0][kGrid.linear(0, 0, 2)] = 1e5;
  CHECK_THROWS_AS(solver.step(1e-3), GasDivergence);
}

TEST_CASE("a step that cannot converge stops at max_iterations and says so", "[gas]") {
  SimpleSettings s;
  s.max_iterations = 3;
  s.residual_tolerance = 1e-14;
  GasSolver solver(kGrid, {}, BoundarySet::fluidised_bed(0.9, true), s, Quick{});
  std::vector<double> eps(kGrid.cell_count(), 0.9);
  eps[4] = 0.5;
  solver.initialise_void_fraction(eps);
  const StepReport r = solver.step(1e-3);
  CHECK(r.iterations == 3);
  CHECK_FALSE(r.converged);
  CHECK(r.continuity_residual >= 0);
  CHECK(r.psi_m < 1e-12);  // the correction still conserves mass at every iteration
}
