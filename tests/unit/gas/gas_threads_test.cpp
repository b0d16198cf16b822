// The gas solver gives the same bytes on 1, 2 and 3 threads: its parallel loops write each node
// once, and its residual sums add z layers in order (parallel_loop.hpp LayerSums). The grid is
// large enough (17,920 cells) that every loop, the momentum assembly's included, forks.
#include <catch2/catch.hpp>
#include <omp.h>

#include "solver/gas/gas_solver.hpp"
#include "tests/unit/gas/bubbling_bed.hpp"

using namespace cfddem;
using namespace cfddem::gas;

namespace {
using testing::bubbling_bed;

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
