// cfddem-bench dem: DEM particle-steps per second on the settled reference bed (k_n 1e4 N/m, e 0.9,
// mu 0.3, dt 5e-6 s), with and without tangential history, for 1 and 2 threads, and at 1/4 and 4
// times the particle count with the same bed height (the bed cut to a quarter of the width, or four
// copies side by side). Compare with LIGGGHTS: reports/generated/dem/ (its inputs in liggghts/).
#include <CLI/CLI.hpp>
#include <omp.h>

#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "solver/bench/benches.hpp"
#include "solver/bench/measure.hpp"
#include "solver/bench/scaled_bed.hpp"
#include "solver/core/input_error.hpp"
#include "solver/dem/bed_file.hpp"
#include "solver/dem/dem_engine.hpp"

namespace {

using namespace cfddem;

struct DemBenchOptions {
  std::string bed = "solver/scenes/reference_bed_settled.csv";
  std::vector<int> threads;
  std::vector<double> scales{0.25, 1.0, 4.0};
  long particle_steps = 35'120'000;  // per timed run: 2000 steps of the reference bed
  int repeats = 3;
  bool json = false;
};

struct Scene {
  dem::Particles particles;
  dem::BoxWalls walls;
};

Scene scaled_bed(const dem::Particles& bed, double scale) {
  const dem::Vec3 box(0.09, 0.008, 0.5);
  auto scaled = bench::scaled_bed(bed, box, scale);
  Scene s{std::move(scaled.particles), {}};
  s.walls.lo = dem::Vec3::Zero();
  s.walls.hi = dem::Vec3(scaled.width, box[1], box[2]);
  return s;
}

nlohmann::json measure(const Scene& scene, int threads, bool history, const DemBenchOptions& o) {
  omp_set_num_threads(threads);
  dem::DemSettings settings;
  settings.walls.lo = scene.walls.lo;
  settings.walls.hi = scene.walls.hi;
  settings.tangential = history ? dem::TangentialModel::spring_history : dem::TangentialModel::viscous;
  dem::Engine engine(scene.particles, settings);
  const long n = static_cast<long>(scene.particles.size());
  const long steps = std::max(10L, o.particle_steps / n);
  engine.run(steps / 10);  // warm-up: first list build, spatial sort, caches
  const long builds_before = engine.list_builds();
  const auto timing = bench::time_median([&] { engine.run(steps); }, o.repeats, 0);
  const double rate = static_cast<double>(n) * static_cast<double>(steps) / timing.median;
  return {{"particles", n},
          {"threads", threads},
          {"tangential_history", history},
          {"steps", steps},
          {"repeats", o.repeats},
          {"seconds_median", timing.median},
          {"seconds", timing.samples},
          {"particle_steps_per_second", rate},
          {"list_builds", engine.list_builds() - builds_before},
          {"listed_pairs_per_particle", static_cast<double>(engine.listed_pairs()) / static_cast<double>(n)},
          {"contacts_per_particle", 2.0 * static_cast<double>(engine.pair_contacts()) / static_cast<double>(n)}};
}

void run_dem_bench(const DemBenchOptions& o) {
  if (o.repeats < 1) throw core::InputError("--repeats", std::to_string(o.repeats), "must be >= 1");
  for (const int t : o.threads)
    if (t < 1) throw core::InputError("--threads", std::to_string(t), "must be >= 1");
  for (const double s : o.scales)
    if (!(s > 0.0 && s <= 16.0)) throw core::InputError("--scales", fmt::format("{}", s), "must be in (0, 16]");
  const dem::Particles bed = dem::read_bed_csv(o.bed);
  const std::vector<int> threads = o.threads.empty() ? std::vector<int>{1, 2} : o.threads;
  nlohmann::json records = nlohmann::json::array();
  for (const double scale : o.scales) {
    const Scene scene = scaled_bed(bed, scale);
    for (const bool history : {true, false})
      for (const int t : threads) {
        auto r = measure(scene, t, history, o);
        r["scale"] = scale;
        if (!o.json)
          std::cout << fmt::format("dem: {:6d} particles, {} thread(s), tangential history {:3}: {:.3e} particle-steps/s "
                                   "({} steps, median of {}, {} list builds, {:.2f} contacts/particle)\n",
                                   r["particles"].get<long>(), t, history ? "on" : "off",
                                   r["particle_steps_per_second"].get<double>(), r["steps"].get<long>(), o.repeats,
                                   r["list_builds"].get<long>(), r["contacts_per_particle"].get<double>());
        records.push_back(std::move(r));
      }
  }
  if (o.json) std::cout << records.dump(2) << "\n";
}

}  // namespace

namespace cfddem::bench {

void add_dem_bench(CLI::App& app) {
  auto& sub = *app.add_subcommand("dem", "DEM particle-steps per second on the settled reference bed (1 and 2 threads, with and without history, 1/4x, 1x, 4x particles)");
  auto o = std::make_shared<DemBenchOptions>();
  sub.add_option("--bed", o->bed, "settled bed CSV (cfddem settle)")->capture_default_str();
  sub.add_option("--threads", o->threads, "thread counts to measure (default: 1 and 2)");
  sub.add_option("--scales", o->scales, "particle-count factors at the same bed height")->capture_default_str();
  sub.add_option("--particle-steps", o->particle_steps, "particle-steps per timed run")->capture_default_str();
  sub.add_option("--repeats", o->repeats, "timed runs per case (the median is reported)")->capture_default_str();
  sub.add_flag("--json", o->json, "print a JSON list of records");
  sub.callback([o] { run_dem_bench(*o); });
}

}  // namespace cfddem::bench
