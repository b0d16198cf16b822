// cfddem run SCENE.json --out DIR: one coupled CFD-DEM simulation (README "cfddem run").
#include <CLI/CLI.hpp>
#include <omp.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <set>

#include <fmt/format.h>

#include "solver/app/commands.hpp"
#include "solver/app/thread_count.hpp"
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

// One line a second on a terminal, every 5 % of the run otherwise (logs stay short).
std::function<void(const simulation::Progress&)> progress_printer() {
  const bool terminal = ::isatty(2) != 0;
  auto last = std::make_shared<double>(-1.0);
  return [terminal, last](const simulation::Progress& p) {
    const double fraction = p.simulated / p.duration;
    const bool due = terminal ? p.wall - *last >= 1.0 : std::floor(fraction * 20) > std::floor(*last * 20);
    if (!due && fraction < 1.0) return;
    *last = terminal ? p.wall : fraction;
    // This segment's rate (a restarted run began at p.simulated_at_start), not the whole run's.
    const double advanced = p.simulated - p.simulated_at_start;
    const double rate = advanced > 0 ? (p.wall - p.wall_at_start) / advanced : 0;
    const double eta = std::max(0.0, rate * (p.duration - p.simulated));  // never "-0 s" at the end
    std::cerr << fmt::format("{}t = {:.4f} / {:.4g} s, {:.2f} wall s per simulated s, {} SIMPLE it., ETA {:.0f} s{}",
                             terminal ? "\r" : "", p.simulated, p.duration, rate, p.simple_iterations, eta,
                             terminal && fraction < 1.0 ? "" : "\n")
              << std::flush;
  };
}

// Bad input found once the run has begun (a bed file, a probe the bed does not have) leaves
// nothing behind: what the run created under --out is removed again, what was there stays.
class OutputGuard {
 public:
  explicit OutputGuard(const fs::path& out) {
    std::error_code ec;
    if (out.empty()) throw core::InputError("--out", "", "must name a folder");
    if (fs::exists(out, ec) && !fs::is_directory(out, ec)) throw core::InputError("--out", out.string(), "must be a folder (it is a file)");
    fs::path created = fs::absolute(out).lexically_normal();
    while (!created.parent_path().empty() && created.parent_path() != created && !fs::exists(created.parent_path(), ec)) {
      created = created.parent_path();
    }
    if (!fs::exists(created, ec)) {
      created_ = created;
      return;
    }
    folder_ = out;
    for (const auto& e : fs::directory_iterator(out, ec)) before_.insert(e.path().filename());
    if (ec) throw core::InputError("--out", out.string(), "must be a readable folder (" + ec.message() + ")");
  }

  void undo() const {
    std::error_code ec;
    if (!created_.empty()) {
      fs::remove_all(created_, ec);
      return;
    }
    for (const auto& e : fs::directory_iterator(folder_, ec)) {
      if (before_.count(e.path().filename()) == 0) fs::remove_all(e.path(), ec);
    }
  }

 private:
  fs::path created_;  // the topmost folder of --out that did not exist (removed whole)
  fs::path folder_;   // --out when it existed, with the entries it held
  std::set<fs::path> before_;
};

void run(const RunOptions& o) {
  const auto scene = scene::read_scene_file(o.scene);
  const int threads = app::thread_count(o.threads, scene.initial.pour ? scene.initial.pour->count : -1);
  omp_set_num_threads(threads);
  const OutputGuard guard(o.out);
  nlohmann::json summary;
  try {
    summary = simulation::run_scene(scene, {o.out, threads, o.restart, o.from_state, o.keep_state, progress_printer(),
                                            [](const std::string& line) { std::cerr << line << "\n"; }});
  } catch (const core::InputError&) {
    guard.undo();
    throw;
  }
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
