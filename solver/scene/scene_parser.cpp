#include "solver/core/json_object.hpp"
#include "solver/scene/scene.hpp"
#include "solver/scene/scene_checks.hpp"
#include "solver/scene/scene_sections.hpp"

namespace cfddem::scene {

namespace {

template <class Reader>
void section(core::JsonObject& root, const char* key, Reader&& read) {
  if (auto o = root.optional_object(key)) {
    read(*o);
    o->finish();
  }
}

}  // namespace

Scene parse_scene(const nlohmann::json& json, const std::filesystem::path& folder) {
  core::JsonObject root(json, "scene");
  Scene s;
  s.name = root.label("name", "scene");
  auto domain = root.object("domain");
  sections::read_domain(domain, s);
  domain.finish();
  auto grid = root.object("grid");
  sections::read_grid(grid, s);
  grid.finish();
  if (root.has("gravity")) {
    const auto g = root.numbers("gravity", 3);
    s.gravity = {g[0], g[1], g[2]};
  }
  section(root, "gas", [&](auto& o) { sections::read_gas(o, s); });
  if (!root.has("gas")) s.boundaries = sections::fluidised_bed_boundaries(s, 0.0);
  auto particles = root.object("particles");
  sections::read_particles(particles, folder, s);
  particles.finish();
  section(root, "contact", [&](auto& o) { sections::read_contact(o, s); });
  section(root, "neighbour_list", [&](auto& o) { sections::read_neighbour_list(o, s); });
  s.dem.time_step = s.coupling.fluid_time_step / s.coupling.dem_substeps;
  section(root, "coupling", [&](auto& o) { sections::read_coupling(o, s); });
  section(root, "void_fraction", [&](auto& o) { sections::read_void_fraction(o, s); });
  section(root, "time", [&](auto& o) { s.duration = o.positive("duration", s.duration); });
  section(root, "statistics", [&](auto& o) {
    const auto w = o.numbers("window", 2);
    s.statistics_window = {w[0], w[1]};
  });
  s.probes.voidage_points = {Vec3(s.domain[0] / 2, s.domain[1] / 2, std::min(0.045, s.domain[2] / 2))};
  section(root, "probes", [&](auto& o) { sections::read_probes(o, s); });
  section(root, "output", [&](auto& o) { sections::read_output(o, s); });
  root.finish();
  s.gas.gravity = s.gravity;
  s.dem.gravity = s.gravity;
  s.dem.walls.lo = Vec3::Zero();
  s.dem.walls.hi = s.domain;
  check_consistency(s);
  return s;
}

Scene read_scene_file(const std::filesystem::path& path) {
  return parse_scene(core::read_json_file(path, "SCENE"), path.parent_path());
}

}  // namespace cfddem::scene
