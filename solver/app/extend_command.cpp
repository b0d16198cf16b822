// cfddem extend DIR --duration T: a finished run continued from its final state to a longer
// duration, in its own folder (README "cfddem run"), so that no simulated second is run twice.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "solver/app/commands.hpp"
#include "solver/app/guarded_run.hpp"
#include "solver/core/input_error.hpp"
#include "solver/core/json_object.hpp"
#include "solver/scene/scene.hpp"
#include "solver/simulation/simulation.hpp"

namespace {

using namespace cfddem;
namespace fs = std::filesystem;
using nlohmann::json;

struct ExtendOptions {
  std::string dir, window;
  double duration = 0;
  int threads = 0;
  bool json = false;
};

// "A:B" in seconds, A < B.
std::array<double, 2> parse_window(const std::string& text) {
  const auto colon = text.find(':');
  std::array<double, 2> w{};
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    std::size_t used = 0;
    w[0] = std::stod(text.substr(0, colon), &used);
    if (used != colon) throw std::invalid_argument("trailing text");
    const std::string end = text.substr(colon + 1);
    w[1] = std::stod(end, &used);
    if (used != end.size()) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw core::InputError("--window", text, "must be two times in seconds as A:B");
  }
  if (!(w[0] >= 0 && w[1] > w[0])) throw core::InputError("--window", text, "must have 0 <= A < B");
  return w;
}

// The run's own scene with the new duration and window. Without --window, a window that ended with
// the run ends with the extension; one that ended earlier stays.
json extended_scene(const ExtendOptions& o) {
  const fs::path file = fs::path(o.dir) / "resolved_scene.json";
  json scene = core::read_json_file(file, "DIR");
  const double old_duration = scene.at("time").at("duration").get<double>();
  auto window = scene.at("statistics").at("window").get<std::array<double, 2>>();
  if (!o.window.empty()) window = parse_window(o.window);
  else if (std::abs(window[1] - old_duration) < 1e-12) window[1] = o.duration;
  scene["time"]["duration"] = o.duration;
  scene["statistics"]["window"] = window;
  return scene;
}

void extend(const ExtendOptions& o) {
  if (!fs::is_directory(o.dir)) throw core::InputError("DIR", o.dir, "must be the folder of a finished run");
  const auto scene = scene::parse_scene(extended_scene(o), o.dir);
  simulation::RunSettings settings;
  settings.out = o.dir;
  settings.extend = true;
  const json summary = app::guarded_run(scene, settings, o.threads);
  if (o.json) {
    std::cout << summary.dump(2) << "\n";
  } else {
    std::cout << fmt::format("{}: extended from {:.4g} s to {:.4g} s in {:.1f} s wall; results in {}\n",
                             core::printable(scene.name), summary.at("extended_from").at("time").get<double>(),
                             summary.at("simulated_seconds").get<double>(),
                             summary.at("wall_seconds").get<double>() -
                                 summary.at("extended_from").at("wall_seconds").get<double>(),
                             o.dir);
  }
}

}  // namespace

namespace cfddem::app {

void add_extend_command(CLI::App& app) {
  auto& sub = *app.add_subcommand("extend", "continue a finished run (kept with --keep-state) to a longer duration, in its folder");
  auto o = std::make_shared<ExtendOptions>();
  sub.add_option("DIR", o->dir, "the run's folder: summary.json, state.bin, resolved_scene.json, series.csv")->required();
  sub.add_option("--duration", o->duration, "the new end time, s; longer than the run's")->required();
  sub.add_option("--window", o->window,
                 "statistics window A:B in s (default: the run's, its end moved to the new duration when it ended with "
                 "the run); no earlier start than the run's");
  sub.add_option("--threads", o->threads, "OpenMP threads, as for `cfddem run`");
  sub.add_flag("--json", o->json, "print the summary as JSON");
  sub.callback([o] { extend(*o); });
}

}  // namespace cfddem::app
