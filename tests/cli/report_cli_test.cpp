// A tiny campaign of the real solver end to end: run, kill -9 in the middle, resume, then
// cfddem-report on the results, and its measured thresholds back into cfddem-advise.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

const fs::path& scratch() {
  static const fs::path dir = cfddem::test::scratch_folder("report");
  return dir;
}

cfddem::test::CommandResult shell(const std::string& command) { return cfddem::test::run_command(command, scratch()); }

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// PCM against exact on the small bed (300 particles), each run 0.05 s (about a second here).
fs::path write_campaign() {
  json scene = json::parse(cfddem::test::slurp(fs::path(CFDDEM_SOURCE_DIR) / "solver" / "scenes" / "small_bed.json"));
  std::ofstream(scratch() / "small_bed.json") << scene.dump();
  const json campaign{{"name", "tiny_pcm"},
                      {"study", "pcm_critical"},
                      {"description", "PCM against exact on the small bed"},
                      {"base_scene", "small_bed.json"},
                      {"axes", {{{"name", "vf"}, {"path", "/void_fraction/method"}, {"values", {"pcm", "exact"}}}}},
                      {"profiles", {{"quick", {{"duration", 0.05}, {"statistics", {0.01, 0.05}}}}}}};
  std::ofstream(scratch() / "tiny.json") << campaign.dump();
  return scratch() / "tiny.json";
}

// Each run gets both cores; passive OpenMP waits keep a busy machine from starving it.
std::string run_command(const fs::path& campaign, const fs::path& out) {
  return "env OMP_WAIT_POLICY=passive '" CFDDEM_STUDY_BIN "' run " + quoted(campaign) + " --out " + quoted(out) + " --jobs 1 --solver '" CFDDEM_BIN "'";
}

// Starts the campaign, kills it (kill -9, the whole process group) once the first run is
// in runs/, and returns how many runs were finished then.
int run_and_kill(const fs::path& campaign, const fs::path& out) {
  const pid_t pid = cfddem::test::start_detached(run_command(campaign, out));
  const fs::path runs = out / "quick" / "runs";
  cfddem::test::kill_when_entry_appears(pid, runs, std::chrono::milliseconds(0), std::chrono::seconds(120));
  int done = 0;
  if (fs::exists(runs)) {
    for (const auto& e : fs::directory_iterator(runs)) done += fs::exists(e.path() / "summary.json");
  }
  return done;
}

}  // namespace

TEST_CASE("a killed two-run campaign resumes and reports", "[report][cli][study]") {
  const fs::path campaign = write_campaign();
  const fs::path out = scratch() / "results";
  fs::remove_all(out);
  const int done_before = run_and_kill(campaign, out);
  CHECK(done_before >= 1);
  const auto resumed = shell(run_command(campaign, out) + " --json");
  REQUIRE(resumed.exit_code == 0);
  CHECK(json::parse(resumed.out).at("skipped") == done_before);
  CHECK(json::parse(resumed.out).at("done") == 2 - done_before);

  const fs::path html = scratch() / "report" / "tiny.html";
  fs::create_directories(html.parent_path());
  const auto report = shell("'" CFDDEM_REPORT_BIN "' " + quoted(out) + " --out " + quoted(html) + " --json");
  REQUIRE(report.exit_code == 0);
  const json summary = json::parse(report.out);
  CHECK(summary.at("campaigns").at(0).at("done") == 2);
  CHECK(summary.at("critical_ratios").at(0).at("criterion") == "(S_c/d_p)_PCM");
  CHECK(summary.at("critical_ratios").at(0).at("found") == false);  // one grid brackets nothing
  const std::string text = cfddem::test::slurp(html);
  CHECK_THAT(text, Contains("<h2>Measured critical ratios against the seed</h2>"));
  CHECK_THAT(text, Contains("<h2>PCM against the exact method (seed Fig. 4)</h2>"));
  CHECK_THAT(text, Contains("data:image/png;base64,iVBORw0KGgo"));  // figures embedded whole
  CHECK_THAT(text, Contains("Runs: 2 done, 0 failed, 0 pending."));
  const std::string md = cfddem::test::slurp(scratch() / "report" / "tiny.md");
  CHECK_THAT(md, Contains("## PCM against the exact method (seed Fig. 4)"));
  CHECK_THAT(md, Contains("](tiny_figures/tiny_pcm_quick_chi_psi.png)"));
  CHECK(fs::file_size(scratch() / "report" / "tiny_figures" / "tiny_pcm_quick_chi_psi.png") > 1000);
  // No staging folder is left beside the report.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(html.parent_path())) ++entries;
  CHECK(entries == 4);  // .html, .md, _figures/, _thresholds.json

  // An a-priori packed-bed check beside the plan (cfddem-study writes one for a campaign whose scene
  // starts from a bed file; the small bed is poured, so it is written by hand here) is reported.
  std::ofstream(out / "quick" / "packed_bed_check.json")
      << json{{"grids", json::array({json::object(), json::object()})},
              {"rule", "PCM harmless: test"},
              {"critical_cell_to_particle", {{"value", 3.62}, {"uncertainty", 0.18}}}}
             .dump();
  REQUIRE(shell("'" CFDDEM_REPORT_BIN "' " + quoted(out) + " --out " + quoted(html)).exit_code == 0);
  CHECK_THAT(cfddem::test::slurp(html),
             Contains("A-priori check of the packed bed the runs start from (2 grids, no CFD; PCM harmless: test): PCM "
                      "harmless from S_c/d_p 3.62 +- 0.18. The runs bracket no dynamic criterion to compare it with."));

  // The measured thresholds (the seed's here, nothing was bracketed) feed cfddem-advise.
  const auto advise = shell("'" CFDDEM_ADVISE_BIN "' --domain 90x8x500mm --dp 1.545mm --json --thresholds " +
                            quoted(scratch() / "report" / "tiny_thresholds.json"));
  REQUIRE(advise.exit_code == 0);
  CHECK(json::parse(advise.out).at("thresholds").at("pcm_cell_to_particle").at("value") == 3.82);
}

TEST_CASE("cfddem-report refuses bad input with exit 2 and writes nothing", "[report][cli][bad-input]") {
  const fs::path empty = scratch() / "not_results";
  fs::create_directories(empty);
  const fs::path out = scratch() / "bad" / "r.html";
  fs::create_directories(out.parent_path());
  auto r = shell("'" CFDDEM_REPORT_BIN "' " + quoted(empty) + " --out " + quoted(out));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("holds no campaign results"));
  r = shell("'" CFDDEM_REPORT_BIN "' " + quoted(empty) + " --out " + quoted(scratch() / "bad" / "r.txt"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("--out: '"));
  CHECK_THAT(r.err, Contains("must name an .html file"));
  r = shell("'" CFDDEM_REPORT_BIN "' " + quoted(empty) + " --out " + quoted(scratch() / "nowhere" / "r.html"));
  CHECK(r.exit_code == 2);
  CHECK(fs::is_empty(out.parent_path()));
}
