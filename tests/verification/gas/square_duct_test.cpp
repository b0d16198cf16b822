// Fully developed laminar flow in a square duct, a three-dimensional check with no-slip walls on
// both lateral axes: for a duct -a < x < a, -b < y < b the flow rate is
//   Q = (4 b a^3 / 3 mu) (-dp/dz) [1 - (192 a / (pi^5 b)) sum_{i odd} tanh(i pi b / 2a) / i^5]
// (White, Viscous Fluid Flow, 3rd ed., Eq. 3-48). The inlet fixes Q, the solver must find dp/dz.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "solver/gas/gas_solver.hpp"

using namespace cfddem;
using namespace cfddem::gas;

namespace {

constexpr double kPi = 3.14159265358979323846;

// -dp/dz of the developed flow in a square duct of side 1 at mean velocity U, mu = 1.
double exact_gradient(double U) {
  const double a = 0.5;
  double sum = 0;
  for (int i = 1; i < 200; i += 2) sum += std::tanh(i * kPi / 2) / std::pow(i, 5);
  return 3 * U / (a * a) / (1 - 192 / std::pow(kPi, 5) * sum);
}

// Relative error of the pressure gradient at mid-length of a duct 5 sides long (Re = 1).
double gradient_error(int n) {
  const grid::StructuredGrid grid({{0, 0, 0}, {1, 1, 5}}, {n, n, 5 * n});
  GasProperties gas;
  gas.density = 1;
  gas.viscosity = 1;
  gas.gravity.setZero();
  SimpleSettings settings;
  settings.residual_tolerance = 1e-8;
  settings.velocity_relaxation = 0.8;
  settings.pressure_relaxation = 0.2;
  GasSolver solver(grid, gas, BoundarySet::fluidised_bed(1.0, /*slip_front_back=*/false), settings, Quick{});
  REQUIRE(solver.solve_steady().converged);
  const int k = grid.cells(2) / 2;
  const double measured =
      (solver.pressure({n / 2, n / 2, k - 1}) - solver.pressure({n / 2, n / 2, k})) / grid.spacing(2);
  return measured / exact_gradient(1.0) - 1;
}

}  // namespace

TEST_CASE("square duct flow gives the exact pressure gradient at second order", "[gas][verification]") {
  const double coarse = gradient_error(6), fine = gradient_error(12);
  const double order = std::log2(std::abs(coarse / fine));
  std::printf("square duct: dp/dz error %.3e (6x6) %.3e (12x12), observed order %.2f\n", coarse, fine, order);
  CHECK(std::abs(fine) < 0.03);
  CHECK(order == Approx(2.0).margin(0.25));
}
