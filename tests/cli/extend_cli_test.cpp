// `cfddem extend DIR --duration T`: a finished run that kept its state goes on in its own folder
// and ends as the longer uninterrupted run would (series and statistics bit for bit); what cannot be
// extended faithfully is refused with exit 2 and the run left as it was.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

const cfddem::test::Scratch scratch_folder{"extend"};
const fs::path& scratch() { return scratch_folder.dir(); }
using cfddem::test::kScenes;
using cfddem::test::slurp;

cfddem::test::CommandResult shell(const std::string& command) { return scratch_folder.shell(command); }

// The small bed until `duration` with statistics over `window`, run into `out`.
int run_small_bed(const fs::path& out, double duration, std::array<double, 2> window, bool keep_state) {
  json scene = json::parse(slurp(kScenes / "small_bed.json"));
  scene["time"]["duration"] = duration;
  scene["statistics"]["window"] = window;
  const fs::path file = scratch() / (out.filename().string() + ".json");
  std::ofstream(file) << scene.dump(2);
  return shell("'" CFDDEM_BIN "' run '" + file.string() + "' --out '" + out.string() + "' --threads 1" +
               (keep_state ? " --keep-state" : ""))
      .exit_code;
}

std::string extend(const fs::path& dir, const std::string& args) {
  return "'" CFDDEM_BIN "' extend '" + dir.string() + "' --threads 1 " + args;
}

json summary_of(const fs::path& dir) { return json::parse(slurp(dir / "summary.json")); }

}  // namespace

TEST_CASE("an extended run ends as the uninterrupted longer run", "[run][cli][extend]") {
  const fs::path part = scratch() / "part", whole = scratch() / "whole";
  REQUIRE(run_small_bed(part, 0.01, {0.005, 0.01}, true) == 0);
  REQUIRE(run_small_bed(whole, 0.02, {0.005, 0.02}, false) == 0);
  const auto r = shell(extend(part, "--duration 0.02 --json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(slurp(part / "series.csv") == slurp(whole / "series.csv"));
  const json extended = json::parse(r.out), uninterrupted = summary_of(whole);
  CHECK(extended == summary_of(part));
  CHECK(extended.at("statistics") == uninterrupted.at("statistics"));  // the window's end followed the run's
  CHECK(extended.at("statistics_window") == json::array({0.005, 0.02}));
  CHECK(extended.at("fluid_steps") == uninterrupted.at("fluid_steps"));
  CHECK(extended.at("extended_from").at("time").get<double>() == Approx(0.01));
  CHECK(json::parse(slurp(part / "resolved_scene.json")).at("time").at("duration") == 0.02);
  CHECK(fs::exists(part / "state.bin"));  // at the new end: it extends again
  REQUIRE(shell(extend(part, "--duration 0.025")).exit_code == 0);
  CHECK(summary_of(part).at("simulated_seconds").get<double>() == Approx(0.025));
}

TEST_CASE("an extension may start its statistics later, over rows the run kept", "[run][cli][extend]") {
  const fs::path part = scratch() / "later", whole = scratch() / "later_whole";
  REQUIRE(run_small_bed(part, 0.01, {0.005, 0.01}, true) == 0);
  REQUIRE(run_small_bed(whole, 0.02, {0.008, 0.02}, false) == 0);
  const auto r = shell(extend(part, "--duration 0.02 --window 0.008:0.02 --json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(json::parse(r.out).at("statistics") == summary_of(whole).at("statistics"));
}

TEST_CASE("what cannot be extended faithfully is refused, the run left as it was", "[run][cli][extend]") {
  const fs::path run = scratch() / "kept", plain = scratch() / "plain";
  REQUIRE(run_small_bed(run, 0.01, {0.005, 0.008}, true) == 0);
  REQUIRE(run_small_bed(plain, 0.01, {0.005, 0.01}, false) == 0);
  const std::string summary = slurp(run / "summary.json"), scene = slurp(run / "resolved_scene.json");
  const std::string series = slurp(run / "series.csv"), state = slurp(run / "state.bin");
  struct Case {
    std::string args;
    fs::path dir;
    const char* says;
  };
  for (const Case& c : {Case{"--duration 0.01", run, "--duration"},
                        Case{"--duration 0.02 --window 0.004:0.02", run, "--window"},  // before the run's window
                        Case{"--duration 0.02 --window 0.005:0.02", run, "--window"},  // 0.008-0.01 not kept
                        Case{"--duration 0.02 --window 0.02:0.01", run, "--window"},
                        Case{"--duration 0.02 --window soon", run, "--window"},
                        Case{"--duration 0.02", plain, "state.bin"},
                        Case{"--duration 0.02", scratch() / "nowhere", "DIR"}}) {
    const auto r = shell(extend(c.dir, c.args));
    INFO(c.args << " in " << c.dir << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(c.says));
  }
  // A scene changed beyond duration and window (here by hand) is no extension of this run.
  json edited = json::parse(scene);
  edited["coupling"]["drag_law"] = "koch_hill";
  std::ofstream(run / "resolved_scene.json") << edited.dump(2) << "\n";
  const auto changed = shell(extend(run, "--duration 0.02"));
  CHECK(changed.exit_code == 2);
  CHECK_THAT(changed.err, Contains("/coupling/drag_law"));
  std::ofstream(run / "resolved_scene.json") << scene;
  CHECK(slurp(run / "summary.json") == summary);
  CHECK(slurp(run / "series.csv") == series);
  CHECK(slurp(run / "state.bin") == state);
  CHECK_FALSE(fs::exists(run / "checkpoint.bin"));
}

TEST_CASE("an extension killed half-way is extended again from the state it left", "[run][cli][extend]") {
  const fs::path run = scratch() / "killed", whole = scratch() / "killed_whole";
  REQUIRE(run_small_bed(run, 0.01, {0.005, 0.01}, true) == 0);
  REQUIRE(run_small_bed(whole, 0.02, {0.005, 0.02}, false) == 0);
  // What a kill leaves: no summary.json, a longer series.csv, state.bin at the old end.
  fs::remove(run / "summary.json");
  std::ofstream(run / "series.csv", std::ios::app) << "0.0105,garbage of the killed extension\n";
  const auto r = shell(extend(run, "--duration 0.02"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(slurp(run / "series.csv") == slurp(whole / "series.csv"));
  CHECK(summary_of(run).at("statistics") == summary_of(whole).at("statistics"));
}
