// The gas solver gives the same bytes on 1, 2 and 3 threads: its parallel loops write each node
// once, and its residual sums add z layers in order (parallel_loop.hpp LayerSums). The grid is
// large enough (17,920 cells) that every loop, the momentum assembly's included, forks.
#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>

#include "solver/gas/gas_solver.hpp"

using namespace cfddem;
using namespace cfddem::gas;

namespace {
constexpr double kPi = 3.14159265358979323846;

// eps of a bed with a rising void (a bubble) whose centre moves with the step.
std::vector<double> bubbling_bed(const grid::StructuredGrid& grid, int step) {
  std::vector<double> eps(grid.cell_count());
  for (std::size_t n = 0; n < eps.size(); ++n) {
    const Vec3 x = grid.cell_centre(grid.ijk(n));
    const double r = std::hypot(x[0] - 0.03 - 0.002 * step, x[2] - 0.05 - 0.004 * step);
    const double bed = x[2] < 0.1 ? 0.45 + 0.05 * std::sin(2 * kPi * x[0] / 0.064) : 1.0;
    eps[n] = r < 0.015 ? 0.95 : bed;
  }
  return eps;
}

struct Outcome {
  GasFields fields;
  std::vector<StepReport> reports;
};

Outcome run_on(int threads) {
  omp_set_num_threads(threads);
  const grid::StructuredGrid grid({{0, 0, 0}, {0.064, 0.004, 0.14}}, {64, 4, 70});
  GasSolver solver(grid, GasProperties{}, BoundarySet::fluidised_bed(0.9, true), SimpleSettings{}, Quick{});
  solver.initialise_void_fraction(bubbling_bed(grid, 0));
  Outcome out;
  for (int step = 1; step <= 3; ++step) {
    solver.set_void_fraction(bubbling_bed(grid, step));
    out.reports.push_back(solver.step(1e-4));
  }
  omp_set_num_threads(1);
  out.fields = solver.fields();
  return out;
}
}  // namespace

TEST_CASE("the gas solver gives the same bytes on 1, 2 and 3 threads", "[gas][threads]") {
  const Outcome one = run_on(1);
  for (const int threads : {2, 3}) {
    const Outcome many = run_on(threads);
    INFO(threads << " threads");
    CHECK(many.fields.pressure == one.fields.pressure);
    for (int a = 0; a < 3; ++a) {
      CHECK(many.fields.velocity[a] == one.fields.velocity[a]);
      CHECK(many.fields.mass_flux[a] == one.fields.mass_flux[a]);
    }
    // The residuals themselves, not only the fields they let through: a reduction that adds the
    // threads' partial sums rounds them differently, which can end SIMPLE an iteration apart.
    for (std::size_t s = 0; s < one.reports.size(); ++s) {
      CHECK(many.reports[s].iterations == one.reports[s].iterations);
      CHECK(many.reports[s].continuity_residual == one.reports[s].continuity_residual);
      CHECK(many.reports[s].momentum_residual == one.reports[s].momentum_residual);
    }
  }
}
