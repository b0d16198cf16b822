// SIMPLEC (Van Doormaal & Raithby 1984) against SIMPLE (Patankar 1980): both must converge to the
// same discrete solution, since they differ only in how an iteration corrects the velocity, and
// SIMPLEC must get there in fewer iterations where drag dominates the momentum balance, as in the
// packed cells of a fluidised bed whose void fraction jumps from step to step (PCM).
// Ergun (1952) drag as in packed_bed_ergun_test.cpp, written independently of solver/drag/.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "solver/gas/gas_solver.hpp"

using namespace cfddem;
using namespace cfddem::gas;

namespace {

constexpr double kDiameter = 1.545e-3;  // reference-bed particles

double ergun_beta(double speed, double eps, const GasProperties& gas) {
  return 150 * (1 - eps) * (1 - eps) * gas.viscosity / (eps * kDiameter * kDiameter) +
         1.75 * (1 - eps) * gas.density * speed / kDiameter;
}

// The reference bed's cross-section, packed to 80 mm, on a PCM-like grid of 4.6 d_p cells.
const grid::StructuredGrid& column() {
  static const grid::StructuredGrid grid({{0, 0, 0}, {0.09, 0.008, 0.16}}, {13, 1, 22});
  return grid;
}

// A packed void fraction that moves from step to step the way PCM's cell counts jump: every cell
// of the bed takes 0.4 +- 0.05, in a pattern that changes with the step.
std::vector<double> packed(int step) {
  const auto& g = column();
  std::vector<double> eps(g.cell_count());
  for (std::size_t n = 0; n < eps.size(); ++n) {
    const auto c = g.ijk(n);
    eps[n] = g.cell_centre(c)[2] < 0.08 ? 0.4 + 0.05 * std::sin(1.7 * c[0] + 2.3 * c[2] + 0.9 * step) : 1.0;
  }
  return eps;
}

struct Outcome {
  double mean_iterations;
  std::vector<double> pressure;
  std::vector<double> vertical_velocity;
};

Outcome run(PressureVelocityCoupling algorithm, double pressure_relaxation, int steps, double tolerance) {
  const GasProperties gas;
  SimpleSettings settings;
  settings.algorithm = algorithm;
  settings.pressure_relaxation = pressure_relaxation;
  settings.residual_tolerance = tolerance;
  settings.max_iterations = 500;
  GasSolver solver(column(), gas, BoundarySet::fluidised_bed(0.9, true), settings, Quick{});
  solver.initialise_void_fraction(packed(0));
  long iterations = 0;
  for (int s = 1; s <= steps; ++s) {
    solver.set_void_fraction(packed(s));
    InterphaseSource& source = solver.interphase_source();
    const auto eps = packed(s);
    for (std::size_t n = 0; n < eps.size(); ++n) {
      const double speed = solver.cell_velocity(column().ijk(n)).norm();
      source.implicit_coefficient[n] = eps[n] < 1 ? ergun_beta(speed, eps[n], gas) : 0.0;
    }
    const StepReport r = solver.step(1e-4);
    REQUIRE(r.converged);
    iterations += r.iterations;
  }
  Outcome out{static_cast<double>(iterations) / steps, {}, {}};
  for (std::size_t n = 0; n < column().cell_count(); ++n) {
    out.pressure.push_back(solver.pressure(column().ijk(n)));
    out.vertical_velocity.push_back(solver.cell_velocity(column().ijk(n))[2]);
  }
  return out;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t n = 0; n < a.size(); ++n) d = std::max(d, std::abs(a[n] - b[n]));
  return d;
}

}  // namespace

TEST_CASE("SIMPLEC and SIMPLE converge to one solution of a packed bed whose void fraction jumps",
          "[gas][verification][simplec]") {
  const int steps = 20;
  const auto simple = run(PressureVelocityCoupling::simple, 0.3, steps, 1e-8);
  const auto simplec = run(PressureVelocityCoupling::simplec, 1.0, steps, 1e-8);
  double top = 0;  // the bed's pressure drop, the scale of the pressure field
  for (double p : simple.pressure) top = std::max(top, std::abs(p));
  const double dp = largest_difference(simple.pressure, simplec.pressure);
  const double du = largest_difference(simple.vertical_velocity, simplec.vertical_velocity);
  std::printf("packed bed, eps jumping: SIMPLE %.1f, SIMPLEC %.1f iterations per step; largest difference "
              "%.2e Pa of %.1f Pa, %.2e m/s\n",
              simple.mean_iterations, simplec.mean_iterations, dp, top, du);
  // Converged to 1e-8: the two agree far inside what a 1e-3 tolerance allows.
  CHECK(dp < 1e-5 * top);
  CHECK(du < 1e-5 * 0.9);
  // Where drag dominates, SIMPLE's pressure correction is under-relaxed to 0.3 and so removes about
  // 30 % of the error per iteration; SIMPLEC's is consistent and taken whole.
  CHECK(simplec.mean_iterations < 0.5 * simple.mean_iterations);
}
