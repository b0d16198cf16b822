#include <catch2/catch.hpp>

#include "solver/core/input_error.hpp"
#include "solver/scene/scene.hpp"

using namespace cfddem;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {
const std::filesystem::path kScenes = CFDDEM_SCENES_DIR;

json minimal() {
  return json::parse(R"({"domain": {"size": [0.09, 0.008, 0.5]}, "grid": {"cells": [26, 2, 140]},
                         "particles": {"initial": {"bed_file": "bed.csv"}}})");
}
scene::Scene parse(const json& j) { return scene::parse_scene(j, "/scenes"); }
}  // namespace

TEST_CASE("the shipped reference scenes are the seed's Table 2 bed", "[scene]") {
  for (const char* u : {"0.9", "1.3", "1.8", "2.3"}) {
    const auto s = scene::read_scene_file(kScenes / (std::string("reference_bed_") + u + ".json"));
    INFO(u);
    CHECK(s.inlet_velocity == std::stod(u));
    CHECK(s.domain.isApprox(core::Vec3(0.09, 0.008, 0.5)));
    CHECK(s.particle_diameter == 1.545e-3);
    CHECK(s.dem.time_step == Approx(5e-6));  // 1e-4 s / 20 sub-steps
    CHECK(s.dem.normal_stiffness == 1e4);
    CHECK(s.dem.restitution == 0.9);
    CHECK(s.dem.friction == 0.3);
    CHECK(s.coupling.fluid_time_step == 1e-4);
    CHECK(std::holds_alternative<drag::Gidaspow>(s.coupling.drag_law));
    CHECK(std::holds_alternative<void_fraction::ExactOverlap>(s.coupling.void_fraction));
    CHECK(s.statistics_window == std::array<double, 2>{5.0, 10.0});
    CHECK(s.probes.pressure_heights == std::vector<double>{0.005, 0.045});
    CHECK(s.initial.bed_file == kScenes / "reference_bed_settled.csv");
    // S_c/d_p about 2.38, the seed's reference grid, inside the white region: S_d/S_c >= 19.3.
    const double sc = std::cbrt(0.09 / 26 * 0.008 / 2 * 0.5 / 140);
    CHECK(sc / 1.545e-3 == Approx(2.38).epsilon(0.01));
    CHECK(std::cbrt(0.09 * 0.008 * 0.5) / sc >= 19.3);
  }
}

TEST_CASE("the shipped PCM reference scene is the 0.9 m/s bed with the seed's PCM and clamp 0.35", "[scene]") {
  // Seed Figs. 2-3: the same bed and grid, only the void fraction differs.
  json exact = scene::resolved_scene(scene::read_scene_file(kScenes / "reference_bed_0.9.json"));
  json pcm = scene::resolved_scene(scene::read_scene_file(kScenes / "reference_bed_0.9_pcm.json"));
  CHECK(pcm.at("void_fraction").at("method") == "pcm");
  CHECK(pcm.at("void_fraction").at("clamp") == 0.35);
  for (json* j : {&exact, &pcm}) {
    j->erase("name");
    j->erase("void_fraction");
  }
  CHECK(pcm == exact);
}

TEST_CASE("defaults come from the modules and the resolved scene round-trips", "[scene]") {
  const auto s = parse(minimal());
  CHECK(s.gas.density == 1.125);
  CHECK(s.simple.residual_tolerance == 1e-3);
  CHECK(s.coupling.dem_substeps == 20);
  CHECK_FALSE(s.coupling.clamp.active());
  CHECK(s.probes.voidage_points.size() == 1);
  CHECK(s.dem.walls.hi.isApprox(s.domain));
  const json resolved = scene::resolved_scene(s);
  CHECK(resolved.at("void_fraction").at("method") == "exact");
  CHECK(resolved.at("gas").at("convection") == "quick");
  CHECK(scene::resolved_scene(scene::parse_scene(resolved, "/scenes")) == resolved);
}

TEST_CASE("every choice is read and written back", "[scene]") {
  json j = minimal();
  j["coupling"] = {{"drag_law", "beetstra"}, {"drag_coupling", "explicit"}, {"interpolation", "trilinear"},
                   {"fluid_time_step", 2e-4}, {"dem_substeps", 40}};
  j["void_fraction"] = {{"method", "pcm"}, {"clamp", 0.35}};
  j["gas"] = {{"convection", "van_leer"},
              {"front_back_walls", "slip"},
              {"simple", {{"pressure_solver", "conjugate_gradient_ic"}, {"intermediate_pressure_tolerance", 0.01}}}};
  j["contact"] = {{"tangential", "viscous"}, {"rolling_friction", 0.1}};
  j["neighbour_list"] = {{"skin", 1.2e-3}, {"near_skin", 0.2e-3}, {"sort_every_builds", 4}};
  const auto s = parse(j);
  CHECK(s.dem.skin == 1.2e-3);
  CHECK(s.dem.near_skin == 0.2e-3);
  CHECK(s.dem.sort_every_builds == 4);
  CHECK(s.coupling.clamp.minimum == 0.35);
  CHECK(s.dem.time_step == Approx(5e-6));
  CHECK(s.boundaries.sides[gas::kFront].kind == gas::SideKind::slip_wall);
  const json r = scene::resolved_scene(s);
  CHECK(r.at("coupling").at("drag_law") == "beetstra");
  CHECK(r.at("coupling").at("drag_coupling") == "explicit");
  CHECK(r.at("coupling").at("interpolation") == "trilinear");
  CHECK(r.at("void_fraction").at("clamp") == 0.35);
  CHECK(r.at("gas").at("simple").at("pressure_solver") == "conjugate_gradient_ic");
  CHECK(s.simple.intermediate_pressure_tolerance == 0.01);
  CHECK(r.at("gas").at("simple").at("intermediate_pressure_tolerance") == 0.01);
  CHECK(r.at("contact").at("tangential") == "viscous");
  CHECK(r.at("neighbour_list").at("skin") == 1.2e-3);
  CHECK(scene::resolved_scene(scene::parse_scene(r, "/scenes")) == r);
}

TEST_CASE("an inlet window and slip side walls are read into the boundaries and written back", "[scene][inlet]") {
  json j = minimal();
  j["gas"] = {{"inlet_window", {{"x", {0.04, 0.05}}}}, {"side_walls", "slip"}};
  const auto s = parse(j);
  REQUIRE(s.boundaries.bottom().window);
  const gas::InletWindow& w = *s.boundaries.bottom().window;
  CHECK((w.lo == std::array<double, 2>{0.04, 0.0}));
  CHECK((w.hi == std::array<double, 2>{0.05, 0.008}));  // no "y": the whole depth
  CHECK(s.boundaries.sides[gas::kLeft].kind == gas::SideKind::slip_wall);
  CHECK(s.boundaries.sides[gas::kRight].kind == gas::SideKind::slip_wall);
  CHECK(s.boundaries.sides[gas::kFront].kind == gas::SideKind::no_slip_wall);
  const json r = scene::resolved_scene(s);
  CHECK(r.at("gas").at("inlet_window").at("y") == json({0.0, 0.008}));
  CHECK(r.at("gas").at("side_walls") == "slip");
  CHECK(scene::resolved_scene(scene::parse_scene(r, "/scenes")) == r);
  // Without a window the resolved scene has none, and reads back the same.
  const json plain = scene::resolved_scene(parse(minimal()));
  CHECK_FALSE(plain.at("gas").contains("inlet_window"));
  CHECK_FALSE(parse(minimal()).boundaries.bottom().window);
  const auto fails = [](json bad, const std::string& message) {
    INFO(bad.dump());
    CHECK_THROWS_WITH(parse(bad), Contains(message));
  };
  j = minimal();
  j["gas"] = {{"inlet_window", {{"x", {0.05, 0.04}}}}};
  fails(j, "scene.gas.inlet_window.x: '[0.05, 0.04]' must be [lo, hi] with 0 <= lo < hi <= 0.09 m");
  j["gas"] = {{"inlet_window", {{"x", {0.04, 0.05}}, {"y", {0, 0.01}}}}};
  fails(j, "scene.gas.inlet_window.y: '[0, 0.01]' must be [lo, hi] with 0 <= lo < hi <= 0.008 m");
  j["gas"] = {{"inlet_window", {{"x", {0.04, 0.05}}, {"z", {0, 0.01}}}}};
  fails(j, "scene.gas.inlet_window.z: '[0,0.01]' is not a known key");
  j["gas"] = {{"side_walls", "rough"}};
  fails(j, "scene.gas.side_walls: 'rough' must be one of");
}

TEST_CASE("SIMPLEC takes the whole pressure correction unless the scene sets its relaxation", "[scene]") {
  json j = minimal();
  CHECK(parse(j).simple.algorithm == gas::PressureVelocityCoupling::simplec);  // the default
  CHECK(parse(j).simple.pressure_relaxation == 1.0);
  j["gas"]["simple"] = {{"algorithm", "simple"}};
  CHECK(parse(j).simple.pressure_relaxation == 0.3);
  j["gas"]["simple"] = {{"algorithm", "simplec"}};
  CHECK(parse(j).simple.algorithm == gas::PressureVelocityCoupling::simplec);
  CHECK(parse(j).simple.pressure_relaxation == 1.0);
  j["gas"]["simple"]["pressure_relaxation"] = 0.8;
  CHECK(parse(j).simple.pressure_relaxation == 0.8);
  j["gas"]["simple"]["algorithm"] = "piso";
  CHECK_THROWS_WITH(parse(j), Catch::Contains("gas.simple.algorithm") && Catch::Contains("simplec"));
}

TEST_CASE("every name of every model family round-trips through the scene and resolved_scene.json", "[scene][catalogue]") {
  // The names come from the families' own catalogues (core/named_choices.hpp), so this covers a new
  // model the moment it joins its variant or table.
  struct Family {
    const char *section, *key;
    std::vector<std::string> names;
    const char* simple = nullptr;  // a key inside gas.simple
  };
  const Family families[] = {
      {"coupling", "drag_law", drag::drag_law_names()},
      {"coupling", "drag_coupling", core::choice_names(coupling::kDragCouplings)},
      {"coupling", "interpolation", core::alternative_names<interpolation::Scheme>()},
      {"void_fraction", "method", void_fraction::method_names()},
      {"gas", "convection", gas::convection_scheme_names()},
      {"contact", "tangential", core::choice_names(dem::kTangentialModels)},
      {"gas", "pressure_solver", core::choice_names(gas::kPressureSolvers), "simple"},
      {"gas", "algorithm", core::choice_names(gas::kPressureVelocityCouplings), "simple"}};
  std::size_t models = 0;
  for (const auto& f : families) {
    CHECK(f.names.size() >= 2);
    for (const auto& name : f.names) {
      INFO(f.section << "." << f.key << " = " << name);
      json j = minimal();
      if (f.simple) j[f.section][f.simple][f.key] = name;
      else j[f.section][f.key] = name;
      const json r = scene::resolved_scene(parse(j));
      CHECK((f.simple ? r.at(f.section).at(f.simple).at(f.key) : r.at(f.section).at(f.key)) == name);
      ++models;
    }
  }
  CHECK(models == 9 + 2 + 2 + 4 + 3 + 3 + 3 + 2);
  // An unknown name is refused with the family's whole list.
  json j = minimal();
  j["coupling"]["drag_law"] = "stokes";
  CHECK_THROWS_WITH(parse(j), Contains("gidaspow, wen_yu, ergun, di_felice, beetstra"));
}

TEST_CASE("bad scenes name the full key path and the rule", "[scene][bad-input]") {
  const auto fails = [](json j, const std::string& message) {
    INFO(j.dump());
    CHECK_THROWS_WITH(parse(j), Contains(message));
  };
  json j = minimal();
  j["grid"]["cels"] = 1;
  fails(j, "scene.grid.cels: '1' is not a known key");
  j = minimal();
  j["coupling"] = {{"drag_law", "stokes"}};
  fails(j, "scene.coupling.drag_law: 'stokes' must be one of gidaspow");
  j = minimal();
  j["void_fraction"] = {{"clamp", 1.5}};
  fails(j, "scene.void_fraction.clamp: '1.5' must lie in [0, 0.999]");
  j = minimal();
  j["particles"]["diameter"] = 0.01;
  fails(j, "scene.particles.diameter: '0.01' must be smaller than the domain's width, depth and height");
  j = minimal();
  j["statistics"] = {{"window", {5, 12}}};
  fails(j, "scene.statistics.window: '[5, 12]' must satisfy");
  j = minimal();
  j["grid"]["cells"] = {26, 0, 140};
  fails(j, "scene.grid.cells: '0' must hold whole cell counts");
  j = minimal();
  j["domain"]["size"] = {0.09, -0.008, 0.5};
  fails(j, "scene.domain.size");
  j = minimal();
  j["particles"]["initial"] = json::object();
  fails(j, "scene.particles.initial: '' needs exactly one of bed_file");
  j = minimal();
  j["gas"] = {{"viscosity", "thick"}};
  fails(j, "scene.gas.viscosity: 'thick' must be a number");
  j = minimal();
  j["probes"] = {{"pressure_heights", {0.6}}};
  fails(j, "scene.probes.pressure_heights: '0.6' must lie in [0, 0.5] m");
  j = minimal();
  j["contact"] = {{"restitution", 0}};
  fails(j, "scene.contact.restitution: '0' must lie in [0.01, 1]");
  j = minimal();
  j["neighbour_list"] = {{"skin", 1e-3}, {"near_skin", 2e-3}};
  fails(j, "scene.neighbour_list.near_skin: '0.002' must lie in [1e-08, 0.001]");
  j = minimal();
  j["gas"] = {{"simple", {{"intermediate_pressure_tolerance", 1e-12}}}};
  fails(j, "scene.gas.simple.intermediate_pressure_tolerance: '1e-12' must lie in [1e-10, 0.5]");
  j = minimal();
  j.erase("grid");
  fails(j, "scene.grid: '' is required and missing");
}

TEST_CASE("probes.tracked_particle is off by default, read, written back and range-checked", "[scene][tracked]") {
  CHECK_FALSE(parse(minimal()).probes.tracked_particle);
  CHECK(scene::resolved_scene(parse(minimal())).at("probes").at("tracked_particle").is_null());
  json j = minimal();
  j["probes"] = {{"tracked_particle", 1601}};
  const auto s = parse(j);
  REQUIRE(s.probes.tracked_particle);
  CHECK(*s.probes.tracked_particle == 1601);
  const json r = scene::resolved_scene(s);
  CHECK(r.at("probes").at("tracked_particle") == 1601);
  CHECK(scene::resolved_scene(scene::parse_scene(r, "/scenes")) == r);
  j["probes"]["tracked_particle"] = nullptr;
  CHECK_FALSE(parse(j).probes.tracked_particle);
  j["probes"]["tracked_particle"] = -1;
  CHECK_THROWS_WITH(parse(j), Contains("scene.probes.tracked_particle: '-1'"));
  j["probes"]["tracked_particle"] = 2.5;
  CHECK_THROWS_WITH(parse(j), Contains("scene.probes.tracked_particle"));
  json poured = minimal();
  poured["particles"]["initial"] = {{"pour", {{"count", 300}}}};
  poured["probes"] = {{"tracked_particle", 300}};  // indices 0..299
  CHECK_THROWS_WITH(parse(poured), Contains("scene.probes.tracked_particle: '300'"));
  poured["probes"]["tracked_particle"] = 299;
  CHECK(*parse(poured).probes.tracked_particle == 299);
}
