// `cfddem run --keep-state` and `--from-state`: a finished run leaves its final state, and a run
// started from it goes on as the longer uninterrupted run would (the same series rows, bit for
// bit), or with other settings (a SIMPLE tolerance); a state that does not fit is refused.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

const fs::path& scratch() {
  static const fs::path dir = cfddem::test::scratch_folder("state");
  return dir;
}
const fs::path kScenes = fs::path(CFDDEM_SOURCE_DIR) / "solver" / "scenes";
using cfddem::test::slurp;

cfddem::test::CommandResult shell(const std::string& command) { return cfddem::test::run_command(command, scratch()); }

// The small bed until `duration`, with changes applied to the scene.
fs::path small_bed(const std::string& name, double duration, const std::function<void(json&)>& change = {}) {
  json scene = json::parse(slurp(kScenes / "small_bed.json"));
  scene["time"]["duration"] = duration;
  scene["statistics"]["window"] = {0.005, duration};
  if (change) change(scene);
  const fs::path file = scratch() / (name + ".json");
  std::ofstream(file) << scene.dump(2);
  return file;
}

std::string run_args(const fs::path& scene, const fs::path& out) {
  return "'" CFDDEM_BIN "' run '" + scene.string() + "' --out '" + out.string() + "' --threads 1";
}

// The data rows of a series after time t (exclusive), as text.
std::vector<std::string> rows_after(const fs::path& series, double t) {
  std::istringstream in(slurp(series));
  std::vector<std::string> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line))
    if (std::stod(line.substr(0, line.find(','))) > t + 1e-12) rows.push_back(line);
  return rows;
}

}  // namespace

TEST_CASE("a run from a kept state writes the rows the uninterrupted run writes", "[run][cli][state]") {
  const fs::path first = scratch() / "first", second = scratch() / "second", whole = scratch() / "whole";
  REQUIRE(shell(run_args(small_bed("short", 0.01), first) + " --keep-state").exit_code == 0);
  REQUIRE(fs::exists(first / "state.bin"));
  const fs::path longer = small_bed("long", 0.02);
  REQUIRE(shell(run_args(longer, whole)).exit_code == 0);
  CHECK_FALSE(fs::exists(whole / "state.bin"));  // only on request
  const auto r = shell(run_args(longer, second) + " --from-state '" + (first / "state.bin").string() + "' --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto continued = rows_after(second / "series.csv", 0.0), uninterrupted = rows_after(whole / "series.csv", 0.01);
  CHECK(continued.size() == 20);  // 0.0105 to 0.02, every 5 steps of 1e-4 s
  CHECK(continued == uninterrupted);
  const json summary = json::parse(r.out);
  CHECK(summary.at("initial_state").at("time").get<double>() == Approx(0.01));
  CHECK(summary.at("fluid_steps").get<long>() == 100);
  CHECK(summary.at("simulated_seconds").get<double>() == Approx(0.01));
  CHECK(summary.at("end_time").get<double>() == Approx(0.02));
}

TEST_CASE("a run from a state may change the numerical settings", "[run][cli][state]") {
  const fs::path first = scratch() / "base";
  REQUIRE(shell(run_args(small_bed("base", 0.01), first) + " --keep-state").exit_code == 0);
  const fs::path tight = small_bed("tight", 0.015, [](json& s) { s["gas"]["simple"]["residual_tolerance"] = 1e-6; });
  const auto r = shell(run_args(tight, scratch() / "tight") + " --from-state '" + (first / "state.bin").string() + "' --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const json summary = json::parse(r.out);
  CHECK(summary.at("simulated_seconds").get<double>() == Approx(0.005));  // this run's, from 0.01 s
  CHECK(summary.at("end_time").get<double>() == Approx(0.015));
  const std::string first_row = rows_after(scratch() / "tight" / "series.csv", 0.0).front();
  CHECK(std::stod(first_row.substr(0, first_row.find(','))) == Approx(0.0105));  // the step after the state's
}

TEST_CASE("a state that does not fit the scene is refused with exit 2 and nothing written", "[run][cli][state]") {
  const fs::path first = scratch() / "fit";
  REQUIRE(shell(run_args(small_bed("fit", 0.01), first) + " --keep-state").exit_code == 0);
  const std::string state = " --from-state '" + (first / "state.bin").string() + "'";
  struct Case {
    const char* name;
    std::function<void(json&)> change;
    const char* says;
  };
  for (const Case& c : {Case{"grid", [](json& s) { s["grid"]["cells"] = {4, 2, 12}; }, "does not match the scene"},
                        Case{"early", [](json& s) { s["time"]["duration"] = 0.01; }, "time.duration"},
                        Case{"step", [](json& s) { s["coupling"]["fluid_time_step"] = 3e-4; s["coupling"]["dem_substeps"] = 60; },
                             "whole number of fluid steps"}}) {
    const fs::path out = scratch() / (std::string("refused_") + c.name);
    const auto r = shell(run_args(small_bed(c.name, 0.02, c.change), out) + state);
    INFO(c.name << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(c.says));
    CHECK_FALSE(fs::exists(out));
  }
  const auto both = shell(run_args(small_bed("both", 0.02), scratch() / "both") + state + " --restart");
  CHECK(both.exit_code == 2);
  CHECK_THAT(both.err, Contains("--from-state"));
  const auto missing = shell(run_args(small_bed("missing", 0.02), scratch() / "missing") + " --from-state /nonexistent/state.bin");
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Contains("--from-state"));
  CHECK_FALSE(fs::exists(scratch() / "missing"));
}
