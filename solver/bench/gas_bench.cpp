// cfddem-bench gas: milliseconds per fluid step and SIMPLE iterations per step of the gas solver
// on the reference domain (90 x 8 x 500 mm, seed Table 2) at the seed's cell ratios, with the
// fixed-bed eps field of the reference bed (0.039 kg of 1150 kg/m3 spheres packed at eps 0.4,
// i.e. 78.5 mm deep) and Ergun drag (solver/README.md section 8) as the implicit interphase source,
// U_sf = 0.9 m/s, dt = 1e-4 s, QUICK, for 1 and 2 threads and each pressure solver.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "solver/bench/benches.hpp"
#include "solver/bench/measure.hpp"
#include "solver/core/input_error.hpp"
#include "solver/gas/gas_solver.hpp"

namespace cfddem::bench {
namespace {

using core::Real;

struct GasBenchOptions {
  bool json = false;
  std::vector<int> threads{1, 2};
  std::vector<double> ratios{1.29, 1.63, 2.38, 3.82, 7.41};
  std::vector<std::string> pressure_solvers{"ldlt", "ldlt_reused", "cg_ic", "cg_jacobi"};
  std::string scheme = "quick";
  int warmup_steps = 3;
  int steps = 7;
  double velocity = 0.9;
  double time_step = 1e-4;
  double tolerance = 1e-3;
};

constexpr double kDiameter = 1.545e-3, kBedHeight = 0.039 / (1150 * 0.6 * 0.09 * 0.008), kPackedEps = 0.4;

gas::PressureSolverKind solver_named(const std::string& name) {
  if (name == "ldlt") return gas::PressureSolverKind::simplicial_ldlt;
  if (name == "cg_ic") return gas::PressureSolverKind::conjugate_gradient_ic;
  if (name == "cg_jacobi") return gas::PressureSolverKind::conjugate_gradient_diagonal;
  if (name == "ldlt_reused") return gas::PressureSolverKind::simplicial_ldlt;
  throw core::InputError("--pressure-solver", name, "must be ldlt, ldlt_reused, cg_ic or cg_jacobi");
}

// Pseudo-2-D grid as in the seed's runs (and cfddem-bench voidfraction): one cell across the
// 8 mm depth, dx = dz chosen so that S_c = (dx dy dz)^(1/3) is closest to ratio * d_p (Eq. 14).
grid::StructuredGrid bed_grid(double ratio) {
  const grid::Box box{{0, 0, 0}, {0.090, 0.008, 0.500}};
  const core::Vec3 l = box.extent();
  const double h = std::sqrt(std::pow(ratio * kDiameter, 3) / l[1]);
  return grid::StructuredGrid(box, {std::max(1, static_cast<int>(std::lround(l[0] / h))), 1,
                                    std::max(1, static_cast<int>(std::lround(l[2] / h)))});
}

// eps of each cell: the packed share of its height at eps 0.4, the rest gas.
std::vector<Real> fixed_bed(const grid::StructuredGrid& g) {
  std::vector<Real> eps(g.cell_count());
  for (std::size_t n = 0; n < eps.size(); ++n) {
    const int k = g.ijk(n)[2];
    const double lo = g.face_position(2, k), hi = g.face_position(2, k + 1);
    const double packed = std::clamp((kBedHeight - lo) / (hi - lo), 0.0, 1.0);
    eps[n] = 1 - packed * (1 - kPackedEps);
  }
  return eps;
}

// Ergun (1952) beta, linearised on the cell speed of the previous step, as the coupling does.
void ergun_source(gas::GasSolver& solver, const std::vector<Real>& eps) {
  const auto& g = solver.grid();
  auto& source = solver.interphase_source();
  const double mu = 1.8e-5, rho = 1.125;
  for (std::size_t n = 0; n < eps.size(); ++n) {
    const double e = eps[n], speed = solver.cell_velocity(g.ijk(n)).norm();
    source.implicit_coefficient[n] =
        e < 1 ? 150 * (1 - e) * (1 - e) * mu / (e * kDiameter * kDiameter) + 1.75 * (1 - e) * rho * speed / kDiameter
              : 0.0;
  }
}

nlohmann::json measure(double ratio, int threads, const std::string& pressure, const GasBenchOptions& o) {
#ifdef _OPENMP
  omp_set_num_threads(threads);
#endif
  const grid::StructuredGrid g = bed_grid(ratio);
  gas::SimpleSettings settings;
  settings.pressure_solver = solver_named(pressure);
  settings.reuse_pressure_factorisation = pressure == "ldlt_reused";
  settings.residual_tolerance = o.tolerance;
  gas::GasSolver solver(g, gas::GasProperties{}, gas::BoundarySet::fluidised_bed(o.velocity, false), settings,
                        gas::convection_scheme_named(o.scheme.c_str()));
  solver.fix_threads(true);  // each record times the thread count it names
  const auto eps = fixed_bed(g);
  solver.initialise_void_fraction(eps);
  std::vector<double> ms, iterations;
  double psi_max = 0;
  int converged = 0;
  for (int s = 0; s < o.warmup_steps + o.steps; ++s) {
    ergun_source(solver, eps);
    gas::StepReport r;
    const double t = seconds([&] { r = solver.step(o.time_step); });
    if (s < o.warmup_steps) continue;
    ms.push_back(1e3 * t);
    iterations.push_back(r.iterations);
    psi_max = std::max(psi_max, r.psi_m);
    converged += r.converged ? 1 : 0;
  }
  double mean_iterations = 0;
  for (double i : iterations) mean_iterations += i;
  mean_iterations /= static_cast<double>(iterations.size());
  const auto& c = g.cells();
  return {{"cell_to_particle", ratio},
          {"cell_to_particle_actual", g.effective_cell_size() / kDiameter},
          {"cells", g.cell_count()},
          {"grid", fmt::format("{}x{}x{}", c[0], c[1], c[2])},
          {"threads", threads},
          {"pressure_solver", pressure},
          {"scheme", o.scheme},
          {"residual_tolerance", o.tolerance},
          {"ms_per_step", median(ms)},
          {"ms_per_step_min", *std::min_element(ms.begin(), ms.end())},
          {"ms_per_step_max", *std::max_element(ms.begin(), ms.end())},
          {"iterations_per_step", mean_iterations},
          {"steps_timed", ms.size()},
          {"steps_converged", converged},
          {"psi_m_max", psi_max}};
}

void run(const GasBenchOptions& o) {
  for (const int t : o.threads)
    if (t < 1) throw core::InputError("--threads", std::to_string(t), "must be >= 1");
  if (o.steps < 1) throw core::InputError("--steps", std::to_string(o.steps), "must be >= 1");
  nlohmann::json records = nlohmann::json::array();
  if (!o.json)
    std::cout << fmt::format("{:>6} {:>6} {:>10} {:>7} {:>3} {:>10} {:>10} {:>8} {:>9}\n", "Sc/dp", "actual", "grid",
                             "cells", "thr", "p-solver", "ms/step", "it/step", "psi_m");
  for (const double ratio : o.ratios)
    for (const auto& pressure : o.pressure_solvers)
      for (const int t : o.threads) {
        const auto r = measure(ratio, t, pressure, o);
        records.push_back(r);
        if (!o.json)
          std::cout << fmt::format("{:>6.2f} {:>6.2f} {:>10} {:>7} {:>3} {:>10} {:>10.2f} {:>8.1f} {:>9.1e}\n", ratio,
                                   r["cell_to_particle_actual"].get<double>(), r["grid"].get<std::string>(),
                                   r["cells"].get<std::size_t>(), t, pressure, r["ms_per_step"].get<double>(),
                                   r["iterations_per_step"].get<double>(), r["psi_m_max"].get<double>())
                    << std::flush;
      }
  if (o.json) std::cout << records.dump(2) << "\n";
}

void setup(CLI::App& sub) {
  auto o = std::make_shared<GasBenchOptions>();
  sub.add_flag("--json", o->json, "print a JSON list of records");
  sub.add_option("--threads", o->threads, "thread counts to measure (default 1 2)");
  sub.add_option("--ratios", o->ratios, "S_c/d_p of the grids (default 1.29 1.63 2.38 3.82 7.41)");
  sub.add_option("--pressure-solver", o->pressure_solvers, "ldlt, ldlt_reused, cg_ic, cg_jacobi (default all four)");
  sub.add_option("--scheme", o->scheme, "convection scheme: quick, van_leer, upwind (default quick)");
  sub.add_option("--steps", o->steps, "timed fluid steps per record (default 7)");
  sub.add_option("--warmup", o->warmup_steps, "untimed steps before them (default 3)");
  sub.add_option("--velocity", o->velocity, "superficial inlet velocity, m/s (default 0.9)");
  sub.add_option("--tolerance", o->tolerance, "normalised residual ending a fluid step (default 1e-3, the solver's)");
  sub.callback([o] { run(*o); });
}

}  // namespace

void add_gas_bench(CLI::App& app) {
  setup(*app.add_subcommand("gas", "ms per fluid step and SIMPLE iterations on the reference bed"));
}

}  // namespace cfddem::bench
