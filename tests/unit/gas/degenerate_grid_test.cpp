// Any of nx, ny, nz may be 1: the staggered layouts then hold only wall faces along that axis.
#include <catch2/catch.hpp>

#include "solver/gas/gas_solver.hpp"

using namespace cfddem;
using namespace cfddem::gas;

TEST_CASE("a one-cell-wide column carries plug flow with the hydrostatic gradient", "[gas]") {
  for (const Index3 cells : {Index3{1, 1, 12}, Index3{3, 1, 1}, Index3{1, 1, 1}, Index3{1, 4, 6}}) {
    const grid::StructuredGrid grid({{0, 0, 0}, {0.01, 0.008, 0.12}}, cells);
    BoundarySet bc = BoundarySet::fluidised_bed(0.5, true);
    bc.side(0, 0).kind = bc.side(0, 1).kind = SideKind::slip_wall;
    GasSolver solver(grid, GasProperties{}, bc, SimpleSettings{}, Quick{});
    std::vector<double> eps(grid.cell_count(), 0.7);
    solver.initialise_void_fraction(eps);
    StepReport r;
    for (int s = 0; s < 3; ++s) r = solver.step(1e-3);
    CHECK(r.converged);
    CHECK(r.psi_m < 1e-12);
    // At rest relative to the walls (slip), the only force on the gas is gravity: dp/dz = rho g.
    const double p_bottom = solver.pressure({0, 0, 0});
    const double z_bottom = grid.centre_position(2, 0);
    const double expected = GasProperties{}.density * 9.81 * (0.12 - z_bottom);
    CHECK(p_bottom == Approx(expected).epsilon(1e-6));
    CHECK(solver.cell_velocity({0, 0, 0})[2] == Approx(0.5 / 0.7).epsilon(1e-9));
  }
}

TEST_CASE("a closed one-cell-deep box at rest stays at rest", "[gas]") {
  const grid::StructuredGrid grid({{0, 0, 0}, {0.05, 0.01, 0.05}}, {5, 1, 5});
  GasSolver solver(grid, GasProperties{}, BoundarySet::closed_box(), SimpleSettings{}, Quick{});
  const StepReport r = solver.step(1e-3);
  CHECK(r.converged);
  for (std::size_t n = 0; n < grid.cell_count(); ++n) CHECK(solver.cell_velocity(grid.ijk(n)).norm() < 1e-12);
  // Hydrostatic balance relative to the pinned cell: p rises by rho g per metre of depth.
  CHECK(solver.pressure({0, 0, 0}) - solver.pressure({0, 0, 4}) == Approx(1.125 * 9.81 * 0.04).epsilon(1e-6));
}
