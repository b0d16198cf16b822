// cfddem settle: pours the reference bed's particles into the 90 x 8 x 500 mm box and lets them
// settle (DEM only); writes the settled bed as CSV (solver/dem/bed_file.hpp) for later scenes.
#include <CLI/CLI.hpp>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "solver/app/commands.hpp"
#include "solver/app/thread_count.hpp"
#include "solver/core/atomic_output.hpp"
#include "solver/core/input_error.hpp"
#include "solver/dem/bed_file.hpp"
#include "solver/dem/settle_bed.hpp"

namespace {

using namespace cfddem;

struct SettleOptions {
  int particles = 17560;
  std::uint64_t seed = 1;
  std::string out;
  double duration = 0.6;
  int threads = 0;
  bool json = false;
};

nlohmann::json summary(const dem::BedStatistics& s, double seconds, const dem::Engine& e) {
  return {{"particles", s.particles},       {"height_m", s.height},
          {"solid_fraction", s.solid_fraction}, {"highest_centre_m", s.highest_centre},
          {"kinetic_energy_J", s.kinetic_energy}, {"contacts_per_particle", s.contacts_per_particle},
          {"simulated_s", e.time()},        {"steps", e.step_count()},
          {"list_builds", e.list_builds()}, {"wall_s", seconds}};
}

// The settled bed; a pour that does not fit is reported against the flag that set it.
dem::Engine settled(const dem::SettleSpec& spec, const std::function<void(const dem::Engine&, const dem::BedStatistics&)>& progress) {
  try {
    return dem::settle_bed(spec, progress);
  } catch (const core::InputError& e) {
    if (e.field() != "count") throw;
    throw core::InputError("--particles", e.value(), e.rule());
  }
}

void settle(const SettleOptions& o) {
  if (o.particles < 1) throw core::InputError("--particles", std::to_string(o.particles), "must be positive");
  dem::SettleSpec spec;
  spec.pour.count = o.particles;
  spec.pour.seed = o.seed;
  spec.duration = o.duration;
  dem::settle_steps(spec, "--duration");
  omp_set_num_threads(app::thread_count(o.threads, o.particles));
  core::require_writable_file(o.out, "--out");
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  auto engine = settled(spec, [&](const dem::Engine& e, const dem::BedStatistics& s) {
    std::cerr << fmt::format("settle: t = {:.3f} / {:.3f} s, KE {:.3e} J, bed height {:.2f} mm, contacts/particle {:.2f}, {:.0f} s\n",
                             e.time(), spec.duration, s.kinetic_energy, 1e3 * s.height, s.contacts_per_particle, elapsed());
  });
  const auto stats = dem::bed_statistics(engine);
  const auto& box = engine.settings().walls;
  dem::write_bed_csv(o.out, engine.particles(),
                     {"cfddem settled bed (DEM only): x width, y depth, z vertical, SI units",
                      fmt::format("box {} x {} x {} m, origin at a corner", box.hi[0] - box.lo[0], box.hi[1] - box.lo[1], box.hi[2] - box.lo[2]),
                      fmt::format("made by: cfddem settle --particles {} --seed {} (duration {} s, dt {} s, k_n {} N/m, e {}, mu {})",
                                  o.particles, o.seed, o.duration, spec.dem.time_step, spec.dem.normal_stiffness,
                                  spec.dem.restitution, spec.dem.friction),
                      fmt::format("bed height 2 z_cm {:.5f} m, solid fraction {:.4f}, kinetic energy {:.3e} J",
                                  stats.height, stats.solid_fraction, stats.kinetic_energy)});
  const auto report = summary(stats, elapsed(), engine);
  if (o.json) std::cout << report.dump(2) << "\n";
  else
    std::cout << fmt::format("settled {} particles: bed height {:.2f} mm, solid fraction {:.3f}, wrote {}\n", stats.particles,
                             1e3 * stats.height, stats.solid_fraction, o.out);
}

}  // namespace

namespace cfddem::app {

void add_settle_command(CLI::App& app) {
  auto& sub = *app.add_subcommand(
      "settle", "pour the reference bed's particles into the box and let them settle; writes the bed as CSV");
  auto o = std::make_shared<SettleOptions>();
  sub.add_option("--particles", o->particles, "number of spheres (d 1.545 mm, 1150 kg/m3)")->capture_default_str();
  sub.add_option("--seed", o->seed, "random seed of the pour")->capture_default_str();
  sub.add_option("--out", o->out, "settled bed, CSV (id,x,y,z,radius,density)")->required();
  sub.add_option("--duration", o->duration, "simulated settling time, s")->capture_default_str();
  sub.add_option("--threads", o->threads, "OpenMP threads, at most 4 per processor (0: chosen from --particles)")
      ->capture_default_str();
  sub.add_flag("--json", o->json, "print the summary as JSON");
  sub.callback([o] { settle(*o); });
}

}  // namespace cfddem::app
