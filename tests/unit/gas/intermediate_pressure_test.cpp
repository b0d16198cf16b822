// gas.simple.intermediate_pressure_tolerance: a looser p' solve in the SIMPLE iterations that do
// not end a step. The last iteration still solves to the final tolerance, so every step must end
// conserving mass as tightly as the default's, with a result as close to a tightly converged step
// as the residual tolerance already allows, and for fewer CG iterations on the kept factors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "solver/gas/gas_solver.hpp"
#include "tests/unit/gas/bubbling_bed.hpp"

using namespace cfddem;
using namespace cfddem::gas;

namespace {
const grid::StructuredGrid kGrid({{0, 0, 0}, {0.064, 0.004, 0.14}}, {32, 2, 70});

struct Outcome {
  GasFields fields;
  std::vector<StepReport> reports;
};

// Three steps of the moving bubble with a drag of the packed layer's size (beta about 2e4 N s/m^4
// at eps 0.45, so the bed holds back about 2 kPa at 0.9 m/s).
Outcome run_with(const SimpleSettings& settings) {
  GasSolver solver(kGrid, GasProperties{}, BoundarySet::fluidised_bed(0.9, true), settings, Quick{});
  solver.initialise_void_fraction(testing::bubbling_bed(kGrid, 0));
  Outcome out;
  for (int step = 1; step <= 3; ++step) {
    const auto eps = testing::bubbling_bed(kGrid, step);
    solver.set_void_fraction(eps);
    auto& drag = solver.interphase_source().implicit_coefficient;
    drag.assign(kGrid.cell_count(), 0.0);
    for (std::size_t n = 0; n < eps.size(); ++n) drag[n] = 2e4 * (1 - eps[n]) / 0.55;
    out.reports.push_back(solver.step(1e-4));
  }
  out.fields = solver.fields();
  return out;
}

double largest_difference(const std::vector<Real>& a, const std::vector<Real>& b) {
  double d = 0;
  for (std::size_t n = 0; n < a.size(); ++n) d = std::max(d, std::abs(a[n] - b[n]));
  return d;
}

int pressure_iterations(const Outcome& o) {
  int total = 0;
  for (const StepReport& r : o.reports) total += r.pressure_solver_iterations;
  return total;
}
}  // namespace

TEST_CASE("a looser p' tolerance before the last SIMPLE iteration keeps each step's mass balance and result",
          "[gas][pressure]") {
  SimpleSettings tight;
  tight.residual_tolerance = 1e-8;
  tight.intermediate_pressure_tolerance = tight.pressure_solver_tolerance;
  const Outcome reference = run_with(tight);
  SimpleSettings every_solve_final;
  every_solve_final.intermediate_pressure_tolerance = every_solve_final.pressure_solver_tolerance;
  const Outcome standard = run_with(every_solve_final);
  REQUIRE(SimpleSettings{}.intermediate_pressure_tolerance == 1e-2);  // the default is the looser one
  const Outcome loose = run_with(SimpleSettings{});
  const double bed_drop = *std::max_element(reference.fields.pressure.begin(), reference.fields.pressure.end());
  REQUIRE(bed_drop > 1000);  // the drag holds a bed's pressure drop
  for (std::size_t s = 0; s < loose.reports.size(); ++s) {
    INFO("step " << s + 1);
    CHECK(loose.reports[s].converged);
    // Continuity over the box: what enters leaves or is stored, to the final p' tolerance.
    const MassFlow& m = loose.reports[s].mass_flow;
    CHECK(std::abs(m.inlet - m.outlet - m.storage_rate) < 1e-9 * m.inlet);
  }
  // Both end within the residual tolerance (1e-3) of the tightly converged step, relative to the
  // bed's pressure drop, and the looser solves move the step by no more than twice the error of
  // solving every iteration's p' to the final tolerance (the two may err on either side of the
  // converged answer).
  const double standard_error = largest_difference(standard.fields.pressure, reference.fields.pressure) / bed_drop;
  const double loose_error = largest_difference(loose.fields.pressure, reference.fields.pressure) / bed_drop;
  CHECK(standard_error < 1e-3);
  CHECK(loose_error < 1e-3);
  CHECK(largest_difference(loose.fields.pressure, standard.fields.pressure) / bed_drop <= 2 * standard_error);
  CHECK(pressure_iterations(loose) < pressure_iterations(standard));
}
