// Plane Poiseuille flow: fully developed laminar flow between two no-slip walls a distance H
// apart has w(x) = 6 U x (H - x) / H^2 for mean velocity U and dp/dz = -12 mu U / H^2
// (e.g. White, Viscous Fluid Flow, 3rd ed., section 3-3). The channel is fed by the uniform
// inlet and is 6 H long; at Re = 1 the entrance disturbance decays like exp(-4.2 z / H)
// (Stokes-flow eigenvalue of the channel), so at mid-length it is below 1e-5 of U and the
// measured error is the discretisation error.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "solver/gas/gas_solver.hpp"

using namespace cfddem;
using namespace cfddem::gas;

namespace {

struct ProfileError {
  double max_relative;       // max |w - w_exact| / max w_exact at mid-length
  double pressure_gradient;  // measured dp/dz at mid-length
  int iterations;
};

ProfileError channel(int cells_across, const ConvectionScheme& scheme) {
  const double H = 1.0, U = 1.0;
  const grid::StructuredGrid grid({{0, 0, 0}, {H, 0.1 * H, 6 * H}}, {cells_across, 1, 6 * cells_across});
  GasProperties gas;
  gas.density = 1.0;
  gas.viscosity = 1.0;  // Re = rho U H / mu = 1
  gas.gravity.setZero();
  BoundarySet bc = BoundarySet::fluidised_bed(U, /*slip_front_back=*/true);
  SimpleSettings settings;
  settings.residual_tolerance = 1e-9;
  settings.velocity_relaxation = 0.8;
  settings.pressure_relaxation = 0.2;
  settings.max_steady_iterations = 4000;
  GasSolver solver(grid, gas, bc, settings, scheme);
  const StepReport report = solver.solve_steady();
  REQUIRE(report.converged);
  const int k = 3 * cells_across;
  double worst = 0;
  for (int i = 0; i < cells_across; ++i) {
    const double x = grid.centre_position(0, i);
    const double exact = 6 * U * x * (H - x) / (H * H);
    const double w = solver.fields().velocity[2][grid.linear(i, 0, 0) + static_cast<std::size_t>(k) * cells_across];
    worst = std::max(worst, std::abs(w - exact) / 1.5);
  }
  const double dpdz = (solver.pressure({0, 0, k}) - solver.pressure({0, 0, k - 1})) / grid.spacing(2);
  return {worst, dpdz, report.iterations};
}

}  // namespace

TEST_CASE("plane Poiseuille flow converges to the parabola at second order", "[gas][verification]") {
  const ProfileError coarse = channel(8, Quick{});
  const ProfileError medium = channel(16, Quick{});
  const ProfileError fine = channel(32, Quick{});
  const double order_1 = std::log2(coarse.max_relative / medium.max_relative);
  const double order_2 = std::log2(medium.max_relative / fine.max_relative);
  std::printf("Poiseuille max rel error: %.3e %.3e %.3e; observed order %.3f %.3f; iterations %d %d %d\n",
              coarse.max_relative, medium.max_relative, fine.max_relative, order_1, order_2, coarse.iterations,
              medium.iterations, fine.iterations);
  CHECK(fine.max_relative < 2e-3);
  CHECK(order_2 == Approx(2.0).margin(0.2));
  CHECK(order_1 == Approx(2.0).margin(0.3));
  // The pressure gradient of the developed flow: -12 mu U / H^2.
  CHECK(fine.pressure_gradient == Approx(-12.0).epsilon(2e-3));
}
