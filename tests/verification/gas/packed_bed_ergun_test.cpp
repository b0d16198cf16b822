// Fixed packed bed: prescribed eps and Ergun drag as the interphase source must give the
// Ergun (1952) pressure drop, S. Ergun, "Fluid flow through packed columns", Chem. Eng. Prog.
// 48 (1952) 89-94:  -dp/dz = 150 mu U (1-eps)^2 / (eps^3 d^2) + 1.75 rho U^2 (1-eps) / (eps^3 d).
// The drag coefficient is written here from the same equation, independently of solver/drag/:
// with f_d = V beta / (1 - eps) (u - v) per particle (solver/README.md section 3, the
// consistent form), the gas in a cell of fixed particles feels beta u, and
//   beta = 150 (1-eps)^2 mu / (eps d^2) + 1.75 (1-eps) rho |u| / d,   U = eps u.
// In model A (-eps grad p) the bed then carries -dp/dz = beta U / eps^2 + rho |g|.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "solver/gas/gas_solver.hpp"

using namespace cfddem;
using namespace cfddem::gas;

namespace {

constexpr double kDiameter = 1.545e-3;  // reference-bed particles, solver/README.md section 1

double ergun_gradient(double U, double eps, const GasProperties& gas) {
  return 150 * gas.viscosity * U * (1 - eps) * (1 - eps) / (eps * eps * eps * kDiameter * kDiameter) +
         1.75 * gas.density * U * U * (1 - eps) / (eps * eps * eps * kDiameter);
}

double ergun_beta(double speed, double eps, const GasProperties& gas) {
  return 150 * (1 - eps) * (1 - eps) * gas.viscosity / (eps * kDiameter * kDiameter) +
         1.75 * (1 - eps) * gas.density * speed / kDiameter;
}

}  // namespace

TEST_CASE("fixed packed bed with Ergun drag gives the Ergun pressure drop", "[gas][verification]") {
  // 90 x 8 mm cross-section of the reference bed, 80 mm packed at eps = 0.4, freeboard above.
  const grid::StructuredGrid grid({{0, 0, 0}, {0.09, 0.008, 0.16}}, {6, 1, 32});
  const double eps_bed = 0.4, bed_top = 0.08;
  const GasProperties gas;
  std::vector<double> eps(grid.cell_count());
  for (std::size_t n = 0; n < eps.size(); ++n) eps[n] = grid.cell_centre(grid.ijk(n))[2] < bed_top ? eps_bed : 1.0;
  // Slip side walls give plug flow, where the balance is exact; the no-slip walls of the reference
  // bed add a Brinkman layer of thickness ~ sqrt(mu eps / beta) << d_p, far below 1 %.
  for (const bool slip_side_walls : {true, false})
    for (const double U : {0.05, 0.3, 0.9, 2.3}) {
      BoundarySet bc = BoundarySet::fluidised_bed(U, true);
      if (slip_side_walls) bc.side(0, 0).kind = bc.side(0, 1).kind = SideKind::slip_wall;
      SimpleSettings settings;
      settings.residual_tolerance = 1e-7;
      GasSolver solver(grid, gas, bc, settings, Quick{});
      solver.initialise_void_fraction(eps);
      // Picard on beta(|u|), the way the coupling linearises drag from the previous step.
      for (int pass = 0; pass < 3; ++pass) {
        InterphaseSource& source = solver.interphase_source();
        for (std::size_t n = 0; n < eps.size(); ++n) {
          const double speed = solver.cell_velocity(grid.ijk(n)).norm();
          source.implicit_coefficient[n] = eps[n] < 1 ? ergun_beta(speed, eps[n], gas) : 0.0;
        }
        REQUIRE(solver.solve_steady().converged);
      }
      // Between cell centres well inside the bed (2nd and 14th of 16 packed cells), column 3.
      const int k_lo = 1, k_hi = 13;
      const double dz = (k_hi - k_lo) * grid.spacing(2);
      const double measured = (solver.pressure({3, 0, k_lo}) - solver.pressure({3, 0, k_hi})) / dz;
      const double expected = ergun_gradient(U, eps_bed, gas) - gas.density * gas.gravity[2];
      std::printf(
          "packed bed (%s side walls) U = %.2f m/s: -dp/dz = %.2f Pa/m, Ergun + rho g = %.2f Pa/m, "
          "error %.2e\n",
          slip_side_walls ? "slip" : "no-slip", U, measured, expected, measured / expected - 1);
      CHECK(measured == Approx(expected).epsilon(0.01));
    }
}
