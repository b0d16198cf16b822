// cfddem check SCENE.json: every check `cfddem run` makes before its first step (the scene, the bed,
// the solver's set-up), with nothing written. cfddem-study runs it on every run of a campaign before
// it writes the campaign's folder (README "Campaigns").
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "solver/app/commands.hpp"
#include "solver/core/input_error.hpp"
#include "solver/scene/scene.hpp"
#include "solver/simulation/simulation.hpp"

namespace {

using namespace cfddem;

struct CheckOptions {
  std::string scene;
  bool json = false;
};

void check(const CheckOptions& o) {
  const auto scene = scene::read_scene_file(o.scene);
  const auto solver = simulation::make_solver(scene, 1);  // throws core::InputError as `run` would
  const long particles = static_cast<long>(solver->dem().particles().size());
  const long cells = static_cast<long>(scene.cells[0]) * scene.cells[1] * scene.cells[2];
  const double steps = scene.duration / scene.coupling.fluid_time_step;
  if (o.json) {
    std::cout << nlohmann::json{{"scene", scene.name}, {"ok", true}, {"particles", particles}, {"cells", cells},
                                {"fluid_steps", steps}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << fmt::format("{}: ok ({} particles, {} cells, {:.0f} fluid steps of {:g} s)\n", core::printable(scene.name), particles,
                             cells, steps, scene.coupling.fluid_time_step);
  }
}

}  // namespace

namespace cfddem::app {

void add_check_command(CLI::App& app) {
  auto& sub = *app.add_subcommand("check", "check a scene as `run` would, writing nothing");
  auto o = std::make_shared<CheckOptions>();
  sub.add_option("SCENE", o->scene, "scene JSON file")->required();
  sub.add_flag("--json", o->json, "print the verdict as JSON");
  sub.callback([o] { check(*o); });
}

}  // namespace cfddem::app
