// cfddem settle: pours particles into a box and lets them settle (DEM only); writes the settled bed
// as CSV (solver/dem/bed_file.hpp) for later scenes. The reference bed by default; any bed from a
// scene's domain, particles and contact section, or from --domain, --dp and --density.
#include <CLI/CLI.hpp>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "solver/app/commands.hpp"
#include "solver/app/thread_count.hpp"
#include "solver/core/atomic_output.hpp"
#include "solver/core/input_error.hpp"
#include "solver/core/units.hpp"
#include "solver/dem/bed_file.hpp"
#include "solver/dem/contact_material.hpp"
#include "solver/dem/settle_bed.hpp"
#include "solver/dem/size_distribution.hpp"
#include "solver/scene/scene.hpp"

namespace {

using namespace cfddem;
using core::Real;
using core::Vec3;

struct SettleOptions {
  std::optional<int> particles;  // else from --mass, the scene's pour, or the reference bed's 17,560
  std::optional<double> mass;    // kg
  std::string scene, domain, dp, dp_file;
  std::optional<double> density;  // kg/m3; else the scene's or the reference's
  std::uint64_t seed = 1;
  std::string out;
  std::optional<double> duration;  // else 0.6 s, longer for a pour taller than the reference bed's 0.2 m
  int threads = 0;
  bool json = false;
};

// Domain, particles and DEM settings: the scene's, then any flag given, else the reference bed's.
struct BedSource {
  Vec3 box{0.09, 0.008, 0.5};
  Real diameter = 1.545e-3, density = 1150.0;
  dem::DemSettings dem;
  int scene_count = 0;  // the scene's pour count, if it pours
  std::string described;  // for the CSV header
  // --dp-file: the sizes to pour; `diameter` is then its largest (the pour lattice is spaced for it).
  std::optional<dem::SizeDistribution> sizes;
  std::string sizes_file;
  Real smallest_diameter() const { return sizes ? sizes->d_min : diameter; }
  Real particle_mass() const {
    return sizes ? dem::mean_particle_mass(*sizes, density) : density * M_PI * diameter * diameter * diameter / 6.0;
  }
};

BedSource source_of(const SettleOptions& o) {
  BedSource b;
  if (!o.scene.empty()) {
    const auto s = scene::read_scene_file(o.scene);
    b.box = s.domain;
    b.diameter = s.particle_diameter;
    b.density = s.particle_density;
    b.dem = s.dem;
    if (s.initial.pour) b.scene_count = s.initial.pour->count;
    b.described = "scene " + o.scene;
  }
  if (!o.domain.empty()) {
    const auto d = core::parse_length_triple(o.domain, "--domain");
    b.box = {d[0], d[1], d[2]};
  }
  if (!o.dp.empty() && !o.dp_file.empty())
    throw core::InputError("--dp-file", o.dp_file, "cannot be combined with --dp: give the sizes one way");
  if (!o.dp.empty()) b.diameter = core::parse_length(o.dp, "--dp");
  if (!o.dp_file.empty()) {
    b.sizes = dem::read_size_distribution(o.dp_file);
    b.sizes_file = o.dp_file;
    b.diameter = b.sizes->d_max;
  }
  if (o.density) {
    if (!(*o.density > 0 && std::isfinite(*o.density)))
      throw core::InputError("--density", fmt::format("{}", *o.density), "must be a positive density, kg/m3");
    b.density = *o.density;
  }
  // Without a scene's time step, one that resolves a contact of these particles (the smallest): at
  // most 1/10 of the collision time (the engine accepts 1/5), and no more than the reference bed's 5e-6 s.
  if (o.scene.empty()) {
    const Real d = b.smallest_diameter();
    const Real mass = b.density * M_PI * d * d * d / 6.0;
    const Real t_c = dem::collision_time(b.dem.normal_stiffness, 0.5 * mass, dem::damping_ratio(b.dem.restitution));
    b.dem.time_step = std::min(b.dem.time_step, 0.1 * t_c);
  }
  return b;
}

int particle_count(const SettleOptions& o, const BedSource& b) {
  if (o.particles && o.mass) throw core::InputError("--mass", fmt::format("{}", *o.mass), "cannot be combined with --particles");
  if (o.particles && *o.particles < 1) throw core::InputError("--particles", std::to_string(*o.particles), "must be positive");
  if (o.particles) return *o.particles;
  if (o.mass) {
    const double one = b.particle_mass();  // the mean one of a size distribution
    const double n = *o.mass / one;
    if (!(*o.mass > 0 && std::isfinite(*o.mass)) || !(n >= 0.5) || n > 1e8)
      throw core::InputError("--mass", fmt::format("{} kg", *o.mass),
                             fmt::format("must be a positive mass of at least one and at most 1e8 spheres of {:.4g} kg",
                                         one));
    return static_cast<int>(std::lround(n));
  }
  return b.scene_count > 0 ? b.scene_count : 17560;
}

nlohmann::json summary(const dem::BedStatistics& s, double seconds, const dem::Engine& e) {
  return {{"particles", s.particles},       {"height_m", s.height},
          {"solid_fraction", s.solid_fraction}, {"highest_centre_m", s.highest_centre},
          {"kinetic_energy_J", s.kinetic_energy}, {"contacts_per_particle", s.contacts_per_particle},
          {"simulated_s", e.time()},        {"steps", e.step_count()},
          {"list_builds", e.list_builds()}, {"wall_s", seconds}};
}

// The particle size for the CSV header: the diameter, or the range of a size distribution.
std::string sizes_of(const BedSource& b) {
  if (!b.sizes) return fmt::format("{}", b.diameter);
  return fmt::format("{}-{} from {}, {} sizes, d_32 {:.6g}", b.sizes->d_min, b.sizes->d_max, b.sizes_file,
                     b.sizes->diameters.size(), b.sizes->sauter_mean);
}

// A pour that does not fit is named by the flag that set the count.
dem::PourSpec pour_for(const SettleOptions& o, const BedSource& b, int count) {
  try {
    dem::PourSpec pour = dem::fitted_pour(count, 0.5 * b.diameter, b.density, Vec3::Zero(), b.box, o.seed);
    if (b.sizes)
      for (const double d : dem::particle_diameters(*b.sizes, count, o.seed)) pour.radii.push_back(0.5 * d);
    return pour;
  } catch (const core::InputError& e) {
    throw core::InputError(o.mass ? "--mass" : "--particles", e.value(), e.rule());
  }
}

void settle(const SettleOptions& o) {
  const BedSource b = source_of(o);
  const int count = particle_count(o, b);
  dem::SettleSpec spec;
  spec.pour = pour_for(o, b, count);
  spec.dem = b.dem;
  // The reference bed's 0.6 s for its 0.2 m pour, longer as the fall time for a taller one.
  spec.duration = o.duration ? *o.duration : 0.6 * std::max(1.0, std::sqrt(spec.pour.fill_height / 0.2));
  dem::settle_steps(spec, "--duration");
  omp_set_num_threads(app::thread_count(o.threads, count));
  core::require_writable_file(o.out, "--out");
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  auto engine = dem::settle_bed(spec, [&](const dem::Engine& e, const dem::BedStatistics& s) {
    std::cerr << fmt::format("settle: t = {:.3f} / {:.3f} s, KE {:.3e} J, bed height {:.2f} mm, contacts/particle {:.2f}, {:.0f} s\n",
                             e.time(), spec.duration, s.kinetic_energy, 1e3 * s.height, s.contacts_per_particle, elapsed());
  });
  const auto stats = dem::bed_statistics(engine);
  const auto& box = engine.settings().walls;
  dem::write_bed_csv(o.out, engine.particles(),
                     {"cfddem settled bed (DEM only): x width, y depth, z vertical, SI units",
                      fmt::format("box {} x {} x {} m, origin at a corner", box.hi[0] - box.lo[0], box.hi[1] - box.lo[1], box.hi[2] - box.lo[2]),
                      fmt::format("made by: cfddem settle{} --particles {} --seed {} (d {} m, {} kg/m3, duration {} s, dt {} s, "
                                  "k_n {} N/m, e {}, mu {})",
                                  b.described.empty() ? "" : " (" + b.described + ")", count, o.seed, sizes_of(b), b.density,
                                  spec.duration, spec.dem.time_step, spec.dem.normal_stiffness, spec.dem.restitution,
                                  spec.dem.friction),
                      fmt::format("bed height 2 z_cm {:.5f} m, solid fraction {:.4f}, kinetic energy {:.3e} J",
                                  stats.height, stats.solid_fraction, stats.kinetic_energy)});
  const auto report = summary(stats, elapsed(), engine);
  if (o.json) std::cout << report.dump(2) << "\n";
  else
    std::cout << fmt::format("settled {} particles: bed height {:.2f} mm, solid fraction {:.3f}, {:.2f} contacts per "
                             "particle, wrote {}\n",
                             stats.particles, 1e3 * stats.height, stats.solid_fraction, stats.contacts_per_particle, o.out);
}

}  // namespace

namespace cfddem::app {

void add_settle_command(CLI::App& app) {
  auto& sub = *app.add_subcommand(
      "settle", "pour particles into a box (the reference bed's, or a scene's) and let them settle; writes the bed as CSV");
  auto o = std::make_shared<SettleOptions>();
  sub.add_option("--scene", o->scene, "take the domain, particles (diameter, density, pour count) and contact settings "
                                      "from this scene");
  sub.add_option("--domain", o->domain, "box, as 90x8x500mm (default: the scene's, else the reference bed's)");
  sub.add_option("--dp", o->dp, "particle diameter, as 1.545mm (default: the scene's, else 1.545 mm)");
  sub.add_option("--dp-file", o->dp_file,
                 "particle sizes instead of --dp: CSV with diameter (m) and number_fraction or mass_fraction, or a "
                 "bed's radius column; each size gets its share of the particles");
  sub.add_option("--density", o->density, "particle density, kg/m3 (default: the scene's, else 1150)");
  sub.add_option("--particles", o->particles, "number of spheres (default: the scene's pour count, else 17,560)");
  sub.add_option("--mass", o->mass, "bed mass, kg, instead of --particles");
  sub.add_option("--seed", o->seed, "random seed of the pour")->capture_default_str();
  sub.add_option("--out", o->out, "settled bed, CSV (id,x,y,z,radius,density)")->required();
  sub.add_option("--duration", o->duration,
                 "simulated settling time, s (default: 0.6 s, the reference bed's, times sqrt(pour height / 0.2 m) when taller)");
  sub.add_option("--threads", o->threads, "OpenMP threads, at most 4 per processor (0: chosen from the particle count)")
      ->capture_default_str();
  sub.add_flag("--json", o->json, "print the summary as JSON");
  sub.callback([o] { settle(*o); });
}

}  // namespace cfddem::app
