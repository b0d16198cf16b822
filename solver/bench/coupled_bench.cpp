// cfddem-bench coupled: wall time per simulated second of the reference bed, split into DEM,
// void fraction, gas and coupling, for the void-fraction methods and thread counts asked,
// at the reference particle count and at the scaled counts asked (the cost growth).
#include <CLI/CLI.hpp>
#include <omp.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "solver/bench/benches.hpp"
#include "solver/bench/measure.hpp"
#include "solver/bench/scaled_bed.hpp"
#include "solver/core/state_archive.hpp"
#include "solver/core/input_error.hpp"
#include "solver/dem/bed_file.hpp"
#include "solver/simulation/checkpoint.hpp"
#include "solver/simulation/initial_bed.hpp"
#include "solver/scene/scene.hpp"
#include "solver/simulation/simulation.hpp"

namespace {

using namespace cfddem;

struct Options {
  std::string scene = CFDDEM_SOURCE_DIR "/solver/scenes/reference_bed_0.9.json";
  std::vector<std::string> methods{"exact", "pcm"};
  std::vector<int> threads{1, 2};
  std::vector<double> scales{0.25, 1.0, 4.0};
  std::vector<std::string> algorithms;  // SIMPLE variants; empty: the scene's
  std::string from_state;               // a bubbling state of the scene to start from (scale 1 only)
  std::string particles_from;           // the particles of a state of any grid of the bed (scale 1 only)
  double warm_up = 0;                   // s the scene runs from its initial bed before the records (scale 1 only)
  std::vector<int> cells;               // the scene's grid replaced (NX, NY, NZ); empty: the scene's
  std::vector<double> intermediate_tolerances;  // gas.simple.intermediate_pressure_tolerance; empty: the scene's
  int steps = 20;
  int warmup = 2;
  bool json = false;
};

// The scene with its settled bed scaled in particle count (scaled_bed.hpp): the width and the
// cells across it scale with it, so the cell size and the bed height stay. The scaled bed is
// written beside the other temporary files and read back like any bed file.
scene::Scene scaled_scene(scene::Scene s, double scale) {
  if (scale == 1.0) return s;
  const auto bed = bench::scaled_bed(simulation::initial_bed(s), s.domain, scale);
  const double factor = bed.width / s.domain[0];
  s.domain[0] = bed.width;
  s.dem.walls.hi[0] = bed.width;
  s.cells[0] = std::max(1, static_cast<int>(std::lround(s.cells[0] * factor)));
  s.initial.bed_file = std::filesystem::temp_directory_path() / fmt::format("cfddem-bench-bed-{}-{}.csv", ::getpid(), scale);
  dem::write_bed_csv(s.initial.bed_file, bed.particles, {fmt::format("the reference bed scaled by {}", scale)});
  return s;
}

// The scene with another SIMPLE variant at that variant's default pressure relaxation, as a scene
// naming only the algorithm gets it (scene_sections.cpp).
scene::Scene with_algorithm(scene::Scene s, gas::PressureVelocityCoupling algorithm) {
  if (algorithm == s.simple.algorithm) return s;
  s.simple.algorithm = algorithm;
  s.simple.pressure_relaxation = gas::default_pressure_relaxation(algorithm);
  return s;
}

// The scene on another grid of the same domain (the lower-limit grid of campaign 4, say).
scene::Scene with_cells(scene::Scene s, const std::vector<int>& cells) {
  if (cells.empty()) return s;
  const bool in_range = std::all_of(cells.begin(), cells.end(), [](int n) { return n >= 1 && n <= 1000; });
  if (cells.size() != 3 || !in_range)
    throw core::InputError("--cells", fmt::format("{}", fmt::join(cells, ",")), "must be three cell counts from 1 to 1000");
  s.cells = {cells[0], cells[1], cells[2]};
  return s;
}

// The scene run from its initial bed for `seconds`, as `cfddem run` runs it (bit for bit on any
// thread count, so every machine warms up to the same bubbling state): the sealed state every record
// then starts from, since the settled bed converges in about one SIMPLE iteration and says little of
// a bubbling one. Progress goes to stderr: the warm-up may take longer than the records.
std::string warmed_state(const scene::Scene& s, double seconds, int threads) {
  omp_set_num_threads(threads);
  auto solver = simulation::make_solver(s, threads);
  const long steps = std::lround(seconds / s.coupling.fluid_time_step);
  const double wall = bench::seconds([&] {
    for (long n = 1; n <= steps; ++n) {
      solver->step();
      if (n % 1000 == 0 || n == steps)
        std::cerr << fmt::format("warm-up: t = {:.3f} / {:.3f} s\n", solver->time(), seconds) << std::flush;
    }
  });
  std::cerr << fmt::format("warm-up: {:.0f} wall s on {} threads\n", wall, threads);
  core::StateWriter out;
  solver->save_state(out);
  return out.sealed();
}

nlohmann::json measure(scene::Scene s, const std::string& method, int threads, const std::string& warm, const Options& o) {
  s.coupling.void_fraction = void_fraction::method_from_name(method, "--methods");
  if (method == "pcm") s.coupling.clamp = void_fraction::EpsClamp::at(0.35);  // the seed's PCM runs
  omp_set_num_threads(threads);
  auto solver = simulation::make_solver(s, threads);
  solver->fix_gas_threads(true);  // each record times the thread count it names
  if (!o.from_state.empty()) simulation::CheckpointReader(o.from_state).load_solver(*solver);
  if (!o.particles_from.empty()) simulation::CheckpointReader(o.particles_from).load_particles(*solver);
  if (!warm.empty()) {
    core::StateReader in(warm, "the warm-up state");
    solver->load_state(in);
  }
  const double start = solver->time();
  for (int i = 0; i < o.warmup; ++i) solver->step();
  const auto before = solver->phase_times();
  long iterations = 0, pressure_iterations = 0;
  double psi_m_sum = 0, psi_m_max = 0;
  const double wall = bench::seconds([&] {
    for (int i = 0; i < o.steps; ++i) {
      const auto gas = solver->step().gas;
      iterations += gas.iterations;
      pressure_iterations += gas.pressure_solver_iterations;
      psi_m_sum += std::abs(gas.psi_m);
      psi_m_max = std::max(psi_m_max, std::abs(gas.psi_m));
    }
  });
  const auto& after = solver->phase_times();
  // The particles' positions and velocities at the end: the same computation gives the same bytes on
  // any thread count, and a bubbling bed soon turns any other difference into a different bed.
  core::StateWriter end_state;
  end_state.values(solver->dem().particles().position);
  end_state.values(solver->dem().particles().velocity);
  const double simulated = o.steps * s.coupling.fluid_time_step;
  const auto per = [&](double a, double b) { return (a - b) / simulated; };
  const double sc = std::cbrt(s.domain.prod() / (s.cells[0] * s.cells[1] * s.cells[2]));
  return {{"particles", solver->dem().particles().size()},
          {"domain", {s.domain[0], s.domain[1], s.domain[2]}},
          {"cell_to_particle", sc / s.particle_diameter},
          {"cells", s.cells},
          {"method", method},
          {"threads", threads},
          {"algorithm", core::name_of_choice(gas::kPressureVelocityCouplings, s.simple.algorithm)},
          {"from_state", o.from_state.empty() ? nlohmann::json() : nlohmann::json(o.from_state)},
          {"particles_from", o.particles_from.empty() ? nlohmann::json() : nlohmann::json(o.particles_from)},
          {"warm_up_seconds", o.warm_up},
          {"untimed_steps", o.warmup},
          {"start_time", start},
          {"fluid_steps", o.steps},
          {"simulated_seconds", simulated},
          {"wall_seconds_per_simulated_second", wall / simulated},
          {"intermediate_pressure_tolerance", s.simple.intermediate_pressure_tolerance},
          {"simple_iterations_per_step", static_cast<double>(iterations) / o.steps},
          {"pressure_solver_iterations_per_step", static_cast<double>(pressure_iterations) / o.steps},
          {"mean_abs_psi_m", psi_m_sum / o.steps},
          {"max_abs_psi_m", psi_m_max},
          {"dem", per(after.dem, before.dem)},
          {"void_fraction", per(after.void_fraction, before.void_fraction)},
          {"gas", per(after.gas, before.gas)},
          {"coupling", per(after.coupling, before.coupling)},
          {"end_particles_crc32", fmt::format("{:08x}", end_state.checksum())}};
}

void print_record(const nlohmann::json& r) {
  std::cout << fmt::format(
      "{:<6} {:<7} {} particles, {} threads: {:.0f} wall s per simulated s (DEM {:.0f}, void fraction {:.0f}, gas {:.0f}, "
      "coupling {:.0f}), {:.1f} SIMPLE iterations per step\n",
      r["method"].get<std::string>(), r["algorithm"].get<std::string>(), r["particles"].get<long>(), r["threads"].get<int>(),
      r["wall_seconds_per_simulated_second"].get<double>(), r["dem"].get<double>(), r["void_fraction"].get<double>(),
      r["gas"].get<double>(), r["coupling"].get<double>(), r["simple_iterations_per_step"].get<double>());
}

void run(const Options& o) {
  for (const double x : o.scales)
    if (!(x > 0.0 && x <= 16.0)) throw core::InputError("--scales", fmt::format("{}", x), "must be in (0, 16]");
  for (const int t : o.threads)
    if (t < 1 || t > 1024) throw core::InputError("--threads", fmt::format("{}", t), "must be from 1 to 1024");
  if (o.threads.empty()) throw core::InputError("--threads", "(none)", "must name a thread count");
  const int starts = !o.from_state.empty() + !o.particles_from.empty() + (o.warm_up > 0);
  if (starts > 0 && (o.scales.size() != 1 || o.scales[0] != 1.0))
    throw core::InputError("--scales", fmt::format("{}", fmt::join(o.scales, ",")),
                           "must be 1 with --from-state, --particles-from or --warm-up");
  if (!(o.warm_up >= 0 && o.warm_up <= 100))
    throw core::InputError("--warm-up", fmt::format("{}", o.warm_up), "must be in [0, 100] s");
  if (starts > 1) {
    const bool particles = !o.particles_from.empty();
    throw core::InputError(particles ? "--particles-from" : "--warm-up",
                           particles ? o.particles_from : fmt::format("{}", o.warm_up),
                           "--from-state, --particles-from and --warm-up each say where to start: give one");
  }
  std::vector<gas::PressureVelocityCoupling> algorithms;
  for (const auto& a : o.algorithms)
    algorithms.push_back(core::choice_named(gas::kPressureVelocityCouplings, a, "--algorithms"));
  for (const auto& m : o.methods) void_fraction::method_from_name(m, "--methods");  // before a long warm-up
  const auto reference = with_cells(scene::read_scene_file(o.scene), o.cells);
  if (algorithms.empty()) algorithms.push_back(reference.simple.algorithm);
  std::vector<double> tolerances = o.intermediate_tolerances;
  for (const double t : tolerances)
    if (!(t >= reference.simple.pressure_solver_tolerance && t < 1))
      throw core::InputError("--intermediate-pressure-tolerances", fmt::format("{}", t),
                             fmt::format("must lie in [{}, 1): the final p' tolerance up", reference.simple.pressure_solver_tolerance));
  if (tolerances.empty()) tolerances.push_back(reference.simple.intermediate_pressure_tolerance);
  // The scene's own method and algorithm warm up, on the most threads asked.
  const std::string warm =
      o.warm_up > 0 ? warmed_state(reference, o.warm_up, *std::max_element(o.threads.begin(), o.threads.end())) : std::string();
  nlohmann::json records = nlohmann::json::array();
  for (const double scale : o.scales) {
    const auto s = scaled_scene(reference, scale);
    for (const auto algorithm : algorithms)
      for (const double tolerance : tolerances)
        for (const auto& m : o.methods)
          for (const int t : o.threads) {
            scene::Scene variant = with_algorithm(s, algorithm);
            variant.simple.intermediate_pressure_tolerance = tolerance;
            auto r = measure(std::move(variant), m, t, warm, o);
            r["scale"] = scale;
            if (!o.json) print_record(r);
            records.push_back(std::move(r));
          }
    if (scale != 1.0) std::filesystem::remove(s.initial.bed_file);
  }
  if (o.json) std::cout << records.dump(2) << "\n";
}

}  // namespace

namespace cfddem::bench {

void add_coupled_bench(CLI::App& app) {
  auto& sub = *app.add_subcommand("coupled", "wall s per simulated s of the reference bed, split into DEM, void fraction, gas, coupling");
  auto o = std::make_shared<Options>();
  sub.add_option("--scene", o->scene, "scene to time (default: the reference bed at 0.9 m/s)");
  sub.add_option("--methods", o->methods, "void-fraction methods")->delimiter(',');
  sub.add_option("--threads", o->threads, "thread counts")->delimiter(',');
  sub.add_option("--scales", o->scales, "particle-count factors at the same bed height (the width and its cells scale)")
      ->delimiter(',')
      ->capture_default_str();
  sub.add_option("--steps", o->steps, "fluid steps timed per record (after the untimed steps)")
      ->check(CLI::Range(1, 1000000));
  sub.add_option("--algorithms", o->algorithms, "SIMPLE variants (simple, simplec; default: the scene's)")->delimiter(',');
  sub.add_option("--from-state", o->from_state,
                 "start every record from this state of the scene (a run's state.bin or checkpoint.bin: a bubbling "
                 "bed rather than the settled one; --scales 1)");
  sub.add_option("--warm-up", o->warm_up,
                 "run the scene (its method and algorithm) this many s from its initial bed first and start every "
                 "record from there: a bubbling bed, reproducible from the commit alone (--scales 1)");
  sub.add_option("--particles-from", o->particles_from,
                 "start every record from the time and particles of this state, on any grid of the bed (the gas "
                 "starts from the scene's initial field: give --untimed-steps 50 or so to let it settle; --scales 1)");
  sub.add_option("--untimed-steps", o->warmup, "fluid steps each record runs before its timed steps")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  sub.add_option("--cells", o->cells, "replace the scene's grid: NX,NY,NZ cells over the same domain")->delimiter(',');
  sub.add_option("--intermediate-pressure-tolerances", o->intermediate_tolerances,
                 "p' tolerances of the SIMPLE iterations that do not end a step, one record each (default: the scene's "
                 "gas.simple.intermediate_pressure_tolerance)")
      ->delimiter(',');
  sub.add_flag("--json", o->json, "print the records as JSON");
  sub.callback([o] { run(*o); });
}

}  // namespace cfddem::bench
