// cfddem-bench coupled: wall time per simulated second of the reference bed, split into DEM,
// void fraction, gas and coupling (issue 6), for the void-fraction methods and thread counts asked.
#include <CLI/CLI.hpp>
#include <omp.h>

#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "solver/bench/bench_registry.hpp"
#include "solver/bench/measure.hpp"
#include "solver/scene/scene.hpp"
#include "solver/simulation/simulation.hpp"

namespace {

using namespace cfddem;

struct Options {
  std::string scene = CFDDEM_SOURCE_DIR "/solver/scenes/reference_bed_0.9.json";
  std::vector<std::string> methods{"exact", "pcm"};
  std::vector<int> threads{1, 2};
  int steps = 20;
  int warmup = 2;
  bool json = false;
};

nlohmann::json measure(scene::Scene s, const std::string& method, int threads, const Options& o) {
  s.coupling.void_fraction = void_fraction::method_from_name(method, "--methods");
  if (method == "pcm") s.coupling.clamp = void_fraction::EpsClamp::at(0.35);  // the seed's PCM runs
  omp_set_num_threads(threads);
  auto solver = simulation::make_solver(s, threads);
  for (int i = 0; i < o.warmup; ++i) solver->step();
  const auto before = solver->phase_times();
  long iterations = 0;
  const double wall = bench::seconds([&] {
    for (int i = 0; i < o.steps; ++i) iterations += solver->step().gas.iterations;
  });
  const auto& after = solver->phase_times();
  const double simulated = o.steps * s.coupling.fluid_time_step;
  const auto per = [&](double a, double b) { return (a - b) / simulated; };
  const double sc = std::cbrt(s.domain.prod() / (s.cells[0] * s.cells[1] * s.cells[2]));
  return {{"particles", solver->dem().particles().size()},
          {"cell_to_particle", sc / s.particle_diameter},
          {"cells", s.cells},
          {"method", method},
          {"threads", threads},
          {"fluid_steps", o.steps},
          {"simulated_seconds", simulated},
          {"wall_seconds_per_simulated_second", wall / simulated},
          {"simple_iterations_per_step", static_cast<double>(iterations) / o.steps},
          {"dem", per(after.dem, before.dem)},
          {"void_fraction", per(after.void_fraction, before.void_fraction)},
          {"gas", per(after.gas, before.gas)},
          {"coupling", per(after.coupling, before.coupling)}};
}

void run(const Options& o) {
  const auto s = scene::read_scene_file(o.scene);
  nlohmann::json records = nlohmann::json::array();
  for (const auto& m : o.methods) {
    for (const int t : o.threads) {
      const auto r = measure(s, m, t, o);
      records.push_back(r);
      if (!o.json) {
        std::cout << fmt::format("{:<6} {} threads: {:.0f} wall s per simulated s (DEM {:.0f}, void fraction {:.0f}, gas {:.0f}, "
                                 "coupling {:.0f}), {:.1f} SIMPLE iterations per step\n",
                                 m, t, r["wall_seconds_per_simulated_second"].get<double>(), r["dem"].get<double>(),
                                 r["void_fraction"].get<double>(), r["gas"].get<double>(), r["coupling"].get<double>(),
                                 r["simple_iterations_per_step"].get<double>());
      }
    }
  }
  if (o.json) std::cout << records.dump(2) << "\n";
}

const bench::Registration registered{
    "coupled", "wall s per simulated s of the reference bed, split into DEM, void fraction, gas, coupling",
    [](CLI::App& sub) {
      auto o = std::make_shared<Options>();
      sub.add_option("--scene", o->scene, "scene to time (default: the reference bed at 0.9 m/s)");
      sub.add_option("--methods", o->methods, "void-fraction methods")->delimiter(',');
      sub.add_option("--threads", o->threads, "thread counts")->delimiter(',');
      sub.add_option("--steps", o->steps, "fluid steps timed per record (after the warm-up)");
      sub.add_flag("--json", o->json, "print the records as JSON");
      sub.callback([o] { run(*o); });
    }};

}  // namespace
