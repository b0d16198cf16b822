// Continuity with a void fraction field, d(eps)/dt + div(eps u) = 0 (solver/README.md section 3):
// gas through a prescribed non-uniform steady eps field keeps its mass flow to round-off
// (psi_m of seed Eq. 15 ~ 0), and through a moving porosity wave the outlet flow differs from the
// inlet flow by exactly the gas stored, which the closed form of the wave predicts.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "solver/gas/face_layout.hpp"
#include "solver/gas/gas_solver.hpp"

using namespace cfddem;
using namespace cfddem::gas;

namespace {

constexpr double kPi = 3.14159265358979323846;

GasProperties air() { return GasProperties{}; }

std::vector<double> sample(const grid::StructuredGrid& grid, const std::function<double(const Vec3&)>& eps) {
  std::vector<double> v(grid.cell_count());
  for (std::size_t n = 0; n < v.size(); ++n) v[n] = eps(grid.cell_centre(grid.ijk(n)));
  return v;
}

// Largest |net outflow + storage| of a cell relative to the inlet mass flow.
double worst_cell_imbalance(const GasSolver& solver, double dt, const std::vector<double>& eps_before) {
  const auto& g = solver.grid();
  const auto& f = solver.fields();
  const std::array<FaceLayout, 3> layouts{FaceLayout(g.cells(), 0), FaceLayout(g.cells(), 1), FaceLayout(g.cells(), 2)};
  double worst = 0, inlet = 0;
  for (int j = 0; j < g.cells(1); ++j)
    for (int i = 0; i < g.cells(0); ++i) inlet += f.mass_flux[2][layouts[2].linear({i, j, 0})];
  for (std::size_t n = 0; n < g.cell_count(); ++n) {
    const Index3 c = g.ijk(n);
    double net = air().density * g.cell_volume() * (f.void_fraction[n] - eps_before[n]) / dt;
    for (int b = 0; b < 3; ++b) {
      Index3 q = c;
      net -= f.mass_flux[b][layouts[b].linear(q)];
      q[b] += 1;
      net += f.mass_flux[b][layouts[b].linear(q)];
    }
    worst = std::max(worst, std::abs(net) / inlet);
  }
  return worst;
}

}  // namespace

TEST_CASE("plug flow through a steady non-uniform eps field conserves mass to round-off", "[gas][verification]") {
  const grid::StructuredGrid grid({{0, 0, 0}, {0.04, 0.008, 0.2}}, {4, 1, 40});
  const double U = 0.5;
  GasSolver solver(grid, air(), BoundarySet::fluidised_bed(U, true), SimpleSettings{}, Quick{});
  // Slip side walls too: with eps depending on z only the exact flow is one-dimensional,
  // eps u = U on every horizontal face.
  BoundarySet slip = BoundarySet::fluidised_bed(U, true);
  slip.side(0, 0).kind = slip.side(0, 1).kind = SideKind::slip_wall;
  GasSolver column(grid, air(), slip, SimpleSettings{}, Quick{});
  const auto eps_z =
      sample(grid, [](const Vec3& x) { return 0.65 + 0.3 * std::sin(2 * kPi * x[2] / 0.2) * x[2] / 0.2; });
  column.initialise_void_fraction(eps_z);
  // A fully three-dimensional field in the no-slip box.
  const auto eps_xz = sample(grid, [](const Vec3& x) {
    return 0.6 + 0.25 * std::cos(2 * kPi * x[0] / 0.04) * std::sin(2 * kPi * x[2] / 0.1) + 0.1 * x[2] / 0.2;
  });
  solver.initialise_void_fraction(eps_xz);
  const double dt = 1e-3;
  for (int step = 0; step < 10; ++step) {
    const StepReport column_report = column.step(dt);
    const StepReport box_report = solver.step(dt);
    CHECK(column_report.psi_m < 1e-12);
    CHECK(box_report.psi_m < 1e-12);
    CHECK(worst_cell_imbalance(solver, dt, eps_xz) < 1e-12);
  }
  // Through every horizontal plane the column carries the inlet flow to round-off (a sum of
  // cell balances); face by face eps u = U holds to the SIMPLE tolerance (residual 1e-4), which
  // leaves a lateral redistribution far below it.
  const FaceLayout z(grid.cells(), 2);
  double worst_plane = 0, worst_face = 0;
  for (int k = 0; k <= grid.cells(2); ++k) {
    double plane = 0;
    for (int i = 0; i < grid.cells(0); ++i) {
      const double superficial =
          column.fields().mass_flux[2][z.linear({i, 0, k})] / (air().density * grid.face_area(2));
      worst_face = std::max(worst_face, std::abs(superficial - U) / U);
      plane += superficial / grid.cells(0);
    }
    worst_plane = std::max(worst_plane, std::abs(plane - U) / U);
  }
  CHECK(worst_plane < 1e-12);
  CHECK(worst_face < 1e-6);
}

TEST_CASE("a moving porosity wave: outflow = inflow - stored gas as the closed form says", "[gas][verification]") {
  // eps(z, t) = 0.7 + 0.2 sin(2 pi (t/T - z/lambda)) in a column of height L = lambda / 2, so
  // the gas stored per unit area, rho int_0^L d(eps)/dt dz, does not vanish.
  const double L = 0.2, lambda = 2 * L, T = 0.25, U = 0.6, dt = 2e-3;
  const grid::StructuredGrid grid({{0, 0, 0}, {0.02, 0.008, L}}, {2, 1, 40});
  BoundarySet slip = BoundarySet::fluidised_bed(U, true);
  slip.side(0, 0).kind = slip.side(0, 1).kind = SideKind::slip_wall;
  GasSolver solver(grid, air(), slip, SimpleSettings{}, Quick{});
  const auto eps_at = [&](double t) {
    return sample(grid, [&](const Vec3& x) { return 0.7 + 0.2 * std::sin(2 * kPi * (t / T - x[2] / lambda)); });
  };
  solver.initialise_void_fraction(eps_at(0));
  const double area = 0.02 * 0.008;
  double worst_closed_form = 0, largest_psi = 0;
  for (int n = 0; n < 60; ++n) {
    const auto before = solver.fields().void_fraction;
    solver.set_void_fraction(eps_at((n + 1) * dt));
    const StepReport r = solver.step(dt);
    REQUIRE(r.converged);
    // Discrete continuity, to round-off.
    CHECK(std::abs(r.mass_flow.outlet - r.mass_flow.inlet + r.mass_flow.storage_rate) < 1e-12 * r.mass_flow.inlet);
    CHECK(worst_cell_imbalance(solver, dt, before) < 1e-12);
    // Closed form at t_{n+1/2}: int_0^L d(eps)/dt dz = 0.2 lambda / T [sin(w t) - sin(w t - 2 pi L / lambda)]...
    const double t = (n + 0.5) * dt, w = 2 * kPi / T;
    const double stored_per_area = 0.2 * lambda / T * (std::sin(w * t) - std::sin(w * t - 2 * kPi * L / lambda));
    const double outlet_superficial = U - stored_per_area;
    const double measured = r.mass_flow.outlet / (air().density * area);
    worst_closed_form = std::max(worst_closed_form, std::abs(measured - outlet_superficial) / (0.2 * lambda / T));
    largest_psi = std::max(largest_psi, r.psi_m);
    CHECK(r.psi_m == Approx(std::abs(stored_per_area) / U).margin(2e-3));
  }
  std::printf("moving porosity: max |U_out - closed form| / amplitude = %.2e, psi_m up to %.3f\n", worst_closed_form,
              largest_psi);
  CHECK(worst_closed_form < 2e-3);
  CHECK(largest_psi > 0.1);  // the wave really stores and releases gas
}
