// `cfddem run` end to end on the shipped small bed, and through cfddem-study.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

// ctest runs every test case in a process of its own: each makes its folder on first use.
const fs::path& scratch() {
  static const fs::path dir = cfddem::test::scratch_folder("run");
  return dir;
}
const fs::path kScenes = fs::path(CFDDEM_SOURCE_DIR) / "solver" / "scenes";

using cfddem::test::slurp;

cfddem::test::CommandResult shell(const std::string& command) { return cfddem::test::run_command(command, scratch()); }

std::string solver_command(const std::string& args) { return "'" CFDDEM_BIN "' " + args; }

}  // namespace

TEST_CASE("the small bed runs end to end and writes every result file", "[run][cli]") {
  const fs::path out = scratch() / "small";
  const auto r = shell(solver_command("run '" + (kScenes / "small_bed.json").string() + "' --out '" + out.string() +
                              "' --threads 1 --json"));
  REQUIRE(r.exit_code == 0);
  const auto summary = json::parse(r.out);
  CHECK(summary.at("fluid_steps") == 200);
  CHECK(summary.at("particles") == 300);
  CHECK(json::parse(slurp(out / "summary.json")) == summary);
  // The source the solver was built from: a 12-digit commit (with "+uncommitted" for a dirty tree), or unknown.
  const std::string commit = summary.at("commit");
  CHECK((commit == "unknown" || commit.find_first_not_of("0123456789abcdef") >= 12));
  // Exact void fraction and a converged SIMPLE: inlet and outlet mass flows balance (seed Eq. 15) but for
  // the gas volume that wall overlaps of soft contacts move; the seed's exact runs stay below 0.0005 %.
  CHECK(summary.at("statistics").at("psi_m").at("max").get<double>() < 5e-6);
  CHECK(summary.at("unconverged_steps") == 0);
  const auto resolved = json::parse(slurp(out / "resolved_scene.json"));
  CHECK(resolved.at("coupling").at("drag_law") == "gidaspow");
  CHECK(resolved.at("particles").at("initial").at("pour").at("count") == 300);
  std::ifstream series(out / "series.csv");
  int lines = 0;
  for (std::string l; std::getline(series, l);) ++lines;
  CHECK(lines == 1 + 200 / 5);
}

TEST_CASE("a bad scene is refused with exit 2 and no results folder", "[run][cli][bad-input]") {
  std::ofstream(scratch() / "bad.json") << R"({"domain": {"size": [0.09, 0.008, 0.5]}, "grid": {"cells": [26, 2, 140]},
      "particles": {"initial": {"bed_file": "x.csv"}}, "coupling": {"drag_law": "stokes"}})";
  const fs::path out = scratch() / "never";
  const auto r = shell(solver_command("run '" + (scratch() / "bad.json").string() + "' --out '" + out.string() + "'"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("scene.coupling.drag_law: 'stokes' must be one of"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("a two-run campaign of the real solver runs and resumes", "[run][cli][study]") {
  json scene = json::parse(slurp(kScenes / "small_bed.json"));
  std::ofstream(scratch() / "bed_scene.json") << scene.dump();
  const json campaign{{"name", "method"},
                      {"base_scene", "bed_scene.json"},
                      {"axes", {{{"name", "method"}, {"path", "/void_fraction/method"}, {"values", {"pcm", "exact"}}}}},
                      {"profiles", {{"quick", {{"duration", 0.003}, {"statistics", {0.001, 0.003}}}}}}};
  std::ofstream(scratch() / "method.json") << campaign.dump();
  const std::string run = "'" CFDDEM_STUDY_BIN "' run '" + (scratch() / "method.json").string() + "' --out '" +
                          (scratch() / "campaign").string() + "' --jobs 1 --solver '" CFDDEM_BIN "' --json";
  const auto first = shell(run);
  REQUIRE(first.exit_code == 0);
  CHECK(json::parse(first.out).at("done") == 2);
  const auto again = shell(run);
  CHECK(json::parse(again.out).at("skipped") == 2);
}

TEST_CASE("a ramped inlet rises linearly to the scene's velocity", "[run][cli]") {
  json scene = json::parse(slurp(kScenes / "small_bed.json"));
  scene["gas"]["inlet_ramp"] = 0.01;
  scene["time"]["duration"] = 0.005;
  scene["statistics"]["window"] = {0.0, 0.005};
  std::ofstream(scratch() / "ramp.json") << scene.dump();
  const fs::path out = scratch() / "ramp";
  REQUIRE(shell(solver_command("run '" + (scratch() / "ramp.json").string() + "' --out '" + out.string() +
                               "' --threads 1")).exit_code == 0);
  std::ifstream series(out / "series.csv");
  std::string line;
  std::getline(series, line);
  REQUIRE(line.rfind("time,inlet_velocity,", 0) == 0);
  int rows = 0;
  while (std::getline(series, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    const double u = std::stod(line.substr(line.find(',') + 1));
    CHECK(u == Approx(1.2 * t / 0.01).epsilon(1e-9));
    ++rows;
  }
  CHECK(rows == 10);
}
