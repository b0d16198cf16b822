// cfddem run SCENE.json --out DIR: one coupled CFD-DEM simulation (README "cfddem run").
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "solver/app/commands.hpp"
#include "solver/app/guarded_run.hpp"
#include "solver/core/atomic_output.hpp"
#include "solver/core/input_error.hpp"
#include "solver/scene/scene.hpp"
#include "solver/simulation/simulation.hpp"

namespace {

using namespace cfddem;
namespace fs = std::filesystem;

struct RunOptions {
  std::string scene, out;
  int threads = 0;
  bool json = false;
  bool restart = false;
  bool keep_state = false;
  std::string from_state;
};

void run(const RunOptions& o) {
  const auto scene = scene::read_scene_file(o.scene);
  simulation::RunSettings settings;
  settings.out = o.out;
  settings.restart = o.restart;
  settings.from_state = o.from_state;
  settings.keep_state = o.keep_state;
  const nlohmann::json summary = app::guarded_run(scene, settings, o.threads);
  if (o.json) {
    std::cout << summary.dump(2) << "\n";
  } else {
    std::cout << fmt::format("{}: {:.4g} s simulated in {:.1f} s wall ({:.3g} particle-steps/s); results in {}\n",
                             core::printable(scene.name), summary.at("simulated_seconds").get<double>(),
                             summary.at("wall_seconds").get<double>(),
                             summary.at("particle_steps_per_second").get<double>(), o.out);
  }
}

}  // namespace

namespace cfddem::app {

void add_run_command(CLI::App& app) {
  auto& sub = *app.add_subcommand("run", "run one coupled CFD-DEM simulation of a scene");
  auto o = std::make_shared<RunOptions>();
  sub.add_option("SCENE", o->scene, "scene JSON file (solver/scenes/ has the reference bed)")->required();
  sub.add_option("--out", o->out, "results folder (resolved_scene.json, series.csv, summary.json, vtk/, checkpoint.bin while running)")->required();
  sub.add_option("--threads", o->threads,
                 "OpenMP threads, at most 4 per processor (0: OMP_NUM_THREADS, else 1 below 2,000 poured particles, "
                 "all processors otherwise)");
  sub.add_flag("--json", o->json, "print the summary as JSON");
  sub.add_flag("--restart", o->restart,
               "continue from DIR/checkpoint.bin (written every output.checkpoint_every s; same scene required)");
  sub.add_option("--from-state", o->from_state,
                 "start from the state another run left (its DIR/state.bin or checkpoint.bin): same particles and grid, "
                 "any other setting; runs from that state's time to time.duration");
  sub.add_flag("--keep-state", o->keep_state, "write DIR/state.bin, the final state, to continue from later (--from-state)");
  sub.callback([o] { run(*o); });
}

}  // namespace cfddem::app
