// cfddem-study end to end against a fake solver: a two-axis campaign, a failed run that
// does not stop the others, resume after kill -9, solvers that die with a killed runner, and a
// folder of another campaign.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

const fs::path kDir = cfddem::test::scratch_folder("study");

using cfddem::test::slurp;

cfddem::test::CommandResult study(const std::string& args) {
  fs::create_directories(kDir);
  return cfddem::test::run_command("'" CFDDEM_STUDY_BIN "' " + args, kDir);
}

// A campaign over grid ratio and method; `sleep` makes every run sleep, `fail_pcm` makes PCM fail,
// `hold` (a file) makes every run wait while it exists.
fs::path write_campaign(const std::string& name, double sleep, bool fail_pcm, const std::string& hold = "") {
  fs::create_directories(kDir);
  json scene = json::parse(R"({"domain": {"size": [0.09, 0.008, 0.5]}, "particles": {"diameter": 0.001545},
      "grid": {"cells": [25, 2, 139]}, "time": {"duration": 10}, "statistics": {"window": [5, 10]},
      "void_fraction": {"method": "exact"}, "fake": {"sleep": 0, "fail": false}})");
  scene["fake"]["sleep"] = sleep;
  if (!hold.empty()) scene["fake"]["hold"] = hold;
  std::ofstream(kDir / (name + "_scene.json")) << scene.dump();
  json axes = json::array({json{{"name", "ratio"}, {"cell_to_particle", {2.38, 3.82}}}});
  axes.push_back(fail_pcm ? json{{"name", "fail"}, {"path", "/fake/fail"}, {"values", {true, false}}}
                          : json{{"name", "method"}, {"path", "/void_fraction/method"}, {"values", {"pcm", "exact"}}});
  const json c{{"name", name}, {"base_scene", name + "_scene.json"}, {"axes", axes},
               {"profiles", {{"quick", {{"duration", 1.0}, {"statistics", {0.5, 1.0}}}}}}};
  std::ofstream(kDir / (name + ".json")) << c.dump();
  return kDir / (name + ".json");
}

std::string run_args(const fs::path& campaign, const fs::path& out, int jobs = 2) {
  return "run '" + campaign.string() + "' --out '" + out.string() + "' --jobs " + std::to_string(jobs) +
         " --solver '" FAKE_SOLVER_BIN "'";
}

// The processes whose parent is `parent` and that have not ended (zombies count as ended), from /proc.
std::vector<pid_t> live_children(pid_t parent) {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = slurp(e.path() / "stat");
    const auto close = stat.rfind(')');  // the command name may hold spaces and parentheses
    if (close == std::string::npos) continue;
    char state = 0;
    long ppid = 0;
    if (std::sscanf(stat.c_str() + close + 1, " %c %ld", &state, &ppid) == 2 && ppid == parent && state != 'Z')
      out.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return out;
}

bool alive(pid_t pid) {
  const std::string stat = slurp(fs::path("/proc") / std::to_string(pid) / "stat");
  const auto close = stat.rfind(')');
  return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] != 'Z';
}

json status_of(const fs::path& out) { return json::parse(study("status '" + out.string() + "' --json").out); }

}  // namespace

TEST_CASE("a campaign runs every run once and a rerun skips them", "[study][cli]") {
  const auto c = write_campaign("grid_method", 0.0, false);
  const fs::path out = kDir / "out1";
  const auto first = study(run_args(c, out) + " --json");
  REQUIRE(first.exit_code == 0);
  CHECK(json::parse(first.out).at("done") == 4);
  CHECK_THAT(first.err, Contains("[4/4 finished, 0 failed"));
  const auto s = status_of(out).at("profiles").at("quick");
  CHECK(s.at("counts").at("done") == 4);
  // Run-hours spent are the runs' wall seconds (run.json) summed; nothing is left to come.
  double wall = 0;
  for (const auto& r : s.at("runs")) wall += r.at("wall_seconds").get<double>();
  CHECK(wall > 0);
  CHECK(s.at("run_hours").at("spent").get<double>() == Approx(wall / 3600));
  CHECK(s.at("run_hours").at("projected_remaining").get<double>() == 0);
  for (const auto& r : s.at("runs")) {
    const fs::path dir = out / "quick" / "runs" / r.at("id").get<std::string>();
    CHECK(fs::exists(dir / "summary.json"));
    CHECK(json::parse(slurp(dir / "scene.json")).at("time").at("duration") == 1.0);
    CHECK(json::parse(slurp(dir / "run.json")).at("ok") == true);
  }
  const auto again = study(run_args(c, out) + " --json");
  CHECK(again.exit_code == 0);
  CHECK(json::parse(again.out).at("skipped") == 4);
  CHECK(json::parse(again.out).at("done") == 0);
}

TEST_CASE("a pcm_critical campaign checks its grids on the packed bed before the runs and keeps the check",
          "[study][cli][apriori]") {
  const auto c = write_campaign("pcm_apriori", 0.0, false);
  auto spec = json::parse(slurp(c));
  spec["study"] = "pcm_critical";
  spec["axes"][0]["cell_to_particle"] = {2.38, 4.66};
  std::ofstream(c) << spec.dump();
  auto scene = json::parse(slurp(kDir / "pcm_apriori_scene.json"));
  scene["particles"]["initial"]["bed_file"] = std::string(CFDDEM_SOURCE_DIR) + "/solver/scenes/reference_bed_settled.csv";
  std::ofstream(kDir / "pcm_apriori_scene.json") << scene.dump();
  const fs::path out = kDir / "apriori";
  const auto r = study(run_args(c, out));
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, Contains("a-priori PCM check of the packed bed on 2 grids: PCM harmless from S_c/d_p"));
  const auto check = json::parse(slurp(out / "quick" / "packed_bed_check.json"));
  CHECK(check.at("particles") == 17560);
  REQUIRE(check.at("grids").size() == 2);  // the PCM runs' grids, finest first
  const auto& fine = check.at("grids")[0];
  const auto& coarse = check.at("grids")[1];
  CHECK(fine.at("harmless") == false);   // S_c/d_p 2.4: the clamp removes particle volume
  CHECK(coarse.at("harmless") == true);  // 4.7
  const double mid = (fine.at("cell_to_particle").get<double>() + coarse.at("cell_to_particle").get<double>()) / 2;
  CHECK(check.at("critical_cell_to_particle").at("value").get<double>() == Approx(mid));
  // A generic campaign has none.
  const auto plain = write_campaign("pcm_plain", 0.0, false);
  REQUIRE(study(run_args(plain, kDir / "plain")).exit_code == 0);
  CHECK_FALSE(fs::exists(kDir / "plain" / "quick" / "packed_bed_check.json"));
}

TEST_CASE("a diverged run is recorded as failed with its diagnosis and the others finish", "[study][cli]") {
  const auto c = write_campaign("with_failures", 0.0, true);
  const fs::path out = kDir / "out2";
  const auto r = study(run_args(c, out));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Contains("2 run(s) failed"));
  const auto s = status_of(out).at("profiles").at("quick");
  CHECK(s.at("counts").at("done") == 2);
  CHECK(s.at("counts").at("failed") == 2);
  for (const auto& run : s.at("runs")) {
    if (run.at("state") == "failed") CHECK_THAT(run.at("diagnosis").get<std::string>(), Contains("NaN in cell"));
  }
  CHECK_THAT(study("status '" + out.string() + "'").out, Contains("2 done, 2 failed, 0 pending"));
}

TEST_CASE("status shows where a run in progress stands: its time, rate, readings and projected end", "[study][cli]") {
  const auto c = write_campaign("in_progress", 0.0, false);
  const fs::path out = kDir / "out_progress";
  REQUIRE(study(run_args(c, out)).exit_code == 0);
  // One finished run put back in staging as a run that is half-way, with the files the solver and
  // the adaptive loop keep there while it goes on (log.txt, adaptive_progress.json).
  const auto id = status_of(out).at("profiles").at("quick").at("runs")[0].at("id").get<std::string>();
  const fs::path staging = out / "quick" / "staging" / (id + ".4242");
  fs::create_directories(staging.parent_path());
  fs::rename(out / "quick" / "runs" / id, staging);
  std::ofstream(staging / "log.txt") << "t = 6.0001 / 7 s, 1551.07 wall s per simulated s, 4 SIMPLE it., ETA 1551 s\r"
                                        "t = 6.5001 / 7 s, 1000 wall s per simulated s, 4 SIMPLE it., ETA 500 s\r";
  std::ofstream(staging / "adaptive_progress.json")
      << json{{"window", {1.0, 6.0}},
              {"max_duration", 30.0},
              {"projected_duration", 22.5},
              {"projection_capped", false},
              {"targets",
               {{{"target", "p.sd"}, {"value", 82.1}, {"half_width", 17.9}, {"relative_half_width", 0.218},
                 {"accepted_relative_half_width", 0.08}, {"met", false}, {"needs_duration", 38.1}},
                {{"target", "p.frequency"}, {"value", 2.58}, {"half_width", 0.11}, {"relative_half_width", 0.043},
                 {"accepted_relative_half_width", 0.10}, {"met", true}, {"needs_duration", 6.0}}}}}
             .dump();
  const auto s = status_of(out).at("profiles").at("quick");
  CHECK(s.at("counts").at("pending") == 1);
  const auto row = std::find_if(s.at("runs").begin(), s.at("runs").end(), [&](const json& r) { return r.at("id") == id; });
  REQUIRE(row != s.at("runs").end());
  const auto& progress = row->at("progress");
  CHECK(progress.at("simulated") == 6.5001);  // the last progress line, not the first
  CHECK(progress.at("segment_end") == 7.0);
  CHECK(progress.at("wall_per_simulated") == 1000.0);
  CHECK(progress.at("remaining_wall_hours").get<double>() == Approx((22.5 - 6.5001) * 1000.0 / 3600.0));
  const auto text = study("status '" + out.string() + "'").out;
  CHECK_THAT(text, Contains("at t = 6.5 of 7 s, 1000 wall s per simulated s") &&
                       Contains("p.sd 82.1 +- 17.9 (21.8 % > 8 %, needs about 38.1 s)") &&
                       Contains("p.frequency 2.58 +- 0.11 (4.3 % <= 10 %)") &&
                       Contains("projected end 22.5 s, about 4.4 h of wall time to go"));
}

TEST_CASE("a campaign killed with kill -9 resumes with whole results only", "[study][cli][resume]") {
  const auto c = write_campaign("killed", 0.6, false);
  const fs::path out = kDir / "out3";
  // As soon as the first run has finished, kill the runner and its solver in the middle of the next.
  const pid_t pid = cfddem::test::start_detached("'" CFDDEM_STUDY_BIN "' " + run_args(c, out, 1));
  cfddem::test::kill_when_entry_appears(pid, out / "quick" / "runs", std::chrono::milliseconds(200));
  const auto before = status_of(out).at("profiles").at("quick");
  const int done_before = before.at("counts").at("done");
  CHECK(done_before >= 1);
  CHECK(done_before < 4);
  for (const auto& r : before.at("runs")) {
    if (r.at("state") == "done") CHECK(fs::exists(out / "quick" / "runs" / r.at("id").get<std::string>() / "summary.json"));
  }
  CHECK(fs::exists(out / "quick" / "staging"));  // the killed run's half-written folder
  const auto resumed = study(run_args(c, out, 2) + " --json");
  REQUIRE(resumed.exit_code == 0);
  CHECK(json::parse(resumed.out).at("skipped") == done_before);
  CHECK(status_of(out).at("profiles").at("quick").at("counts").at("done") == 4);
  CHECK_FALSE(fs::exists(out / "quick" / "staging"));
}

TEST_CASE("a runner killed with SIGTERM or SIGKILL takes its running solvers with it", "[study][cli][resume]") {
  for (const int signal : {SIGTERM, SIGKILL}) {
    INFO("signal " << signal);
    const fs::path hold = kDir / ("hold_" + std::to_string(signal));
    fs::create_directories(kDir);
    std::ofstream(hold) << "runs wait while this file exists\n";
    REQUIRE(fs::exists(hold));
    const auto c = write_campaign("orphans_" + std::to_string(signal), 0.0, false, hold.string());
    const fs::path out = kDir / ("orphans_out_" + std::to_string(signal));
    const pid_t pid = cfddem::test::start_detached("'" CFDDEM_STUDY_BIN "' " + run_args(c, out, 2));
    std::vector<pid_t> solvers;
    for (int i = 0; i < 400 && solvers.size() < 2; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
      solvers = live_children(pid);
    }
    REQUIRE(solvers.size() == 2);
    ::kill(pid, signal);  // the runner alone, not its process group
    ::waitpid(pid, nullptr, 0);
    bool any_alive = true;
    for (int i = 0; i < 200 && any_alive; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
      any_alive = std::any_of(solvers.begin(), solvers.end(), alive);
    }
    CHECK_FALSE(any_alive);
    fs::remove(hold);
    const auto resumed = study(run_args(c, out, 2) + " --json");  // copes with the killed runs' staging
    REQUIRE(resumed.exit_code == 0);
    CHECK(status_of(out).at("profiles").at("quick").at("counts").at("done") == 4);
    CHECK_FALSE(fs::exists(out / "quick" / "staging"));
  }
}

TEST_CASE("a selection with --only runs the runs it names, given before the campaign file or after", "[study][cli][select]") {
  const auto c = write_campaign("selected", 0.0, false);
  const fs::path out = kDir / "out_only";
  const auto first = study("run --only ratio-3.82_method-pcm '" + c.string() + "' --out '" + out.string() +
                           "' --solver '" FAKE_SOLVER_BIN "' --only ratio-2.38_method-exact --json");
  REQUIRE(first.exit_code == 0);
  CHECK(json::parse(first.out).at("done") == 2);
  const auto s = status_of(out).at("profiles").at("quick");
  CHECK(s.at("counts").at("done") == 2);
  CHECK(s.at("counts").at("pending") == 2);
  for (const auto& r : s.at("runs")) {
    const std::string id = r.at("id");
    const bool named = id.rfind("ratio-3.82_method-pcm", 0) == 0 || id.rfind("ratio-2.38_method-exact", 0) == 0;
    CHECK((r.at("state") == "done") == named);
  }
  const auto none = study(run_args(c, out) + " --only ratio-9");
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.err, Contains("--only: 'ratio-9' matches no run of the profile 'quick'"));
  const auto slurm = study("run '" + c.string() + "' --out '" + out.string() + "' --executor slurm --only ratio-2.38");
  CHECK(slurm.exit_code == 2);
  CHECK_THAT(slurm.err, Contains("--only"));
  CHECK(status_of(out).at("profiles").at("quick").at("counts").at("done") == 2);
}

TEST_CASE("bad campaigns and foreign folders are refused with exit 2, nothing overwritten", "[study][cli][bad-input]") {
  const auto c = write_campaign("first", 0.0, false);
  const fs::path out = kDir / "out4";
  REQUIRE(study(run_args(c, out)).exit_code == 0);
  const auto other = write_campaign("second", 0.0, true);
  const auto r = study(run_args(other, out));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("holds results of another campaign ('first')"));
  CHECK(status_of(out).at("profiles").at("quick").at("counts").at("done") == 4);
  // The same campaign with its second axis edited: the message says what changed.
  const auto edited = write_campaign("first", 0.0, true);
  const auto e = study(run_args(edited, out));
  CHECK(e.exit_code == 2);
  CHECK_THAT(e.err, Contains("holds results of campaign 'first' as it was before its axes (their names, paths or values) changed"));
  CHECK(status_of(out).at("profiles").at("quick").at("counts").at("done") == 4);

  std::ofstream(kDir / "typo.json") << R"({"name": "t", "base_scene": "first_scene.json", "axes": [
      {"name": "m", "path": "/void_fraction/methd", "values": ["pcm"]}],
      "profiles": {"quick": {"duration": 1, "statistics": [0.5, 1]}}})";
  const auto typo = study(run_args(kDir / "typo.json", kDir / "out5"));
  CHECK(typo.exit_code == 2);
  CHECK_THAT(typo.err, Contains("campaign.axes[0].path: '/void_fraction/methd' does not exist in the base scene"));
  CHECK_FALSE(fs::exists(kDir / "out5"));
  CHECK(study("status '" + (kDir / "nothing").string() + "'").exit_code == 2);
}

TEST_CASE("analyze reads a CSV from outside: the digitised experiment", "[study][cli][analyze]") {
  const std::string trace = std::string(CFDDEM_SOURCE_DIR) + "/validation-data/vanwachem2001/relative_pressure.csv";
  const auto r = study("analyze '" + trace + "' --time-column t --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const json j = json::parse(r.out);
  CHECK(j.at("resampled") == true);  // digitised: uneven steps
  const json& p = j.at("columns").at(0);
  CHECK(p.at("name") == "p");
  // van Wachem et al. (2001) report 2.1-2.4 Hz for this bed at 0.9 m/s.
  const double f = p.at("dominant_frequency").at("estimate").at("value").get<double>();
  CHECK(f > 1.8);
  CHECK(f < 2.7);
  CHECK(p.at("sd").at("half_width").get<double>() > 0);
  const auto table = study("analyze '" + trace + "' --time-column t --window 3:6");
  CHECK(table.exit_code == 0);
  CHECK_THAT(table.out, Contains("window 3-6 s (given)"));
}

TEST_CASE("analyze names a bad column or window and exits 2", "[study][cli][analyze][bad-input]") {
  const std::string trace = std::string(CFDDEM_SOURCE_DIR) + "/validation-data/vanwachem2001/relative_pressure.csv";
  const auto column = study("analyze '" + trace + "' --time-column t --column q");
  CHECK(column.exit_code == 2);
  CHECK_THAT(column.err, Contains("--column"));
  const auto window = study("analyze '" + trace + "' --time-column t --window 6:3");
  CHECK(window.exit_code == 2);
  CHECK_THAT(window.err, Contains("--window"));
  const auto time = study("analyze '" + trace + "'");
  CHECK(time.exit_code == 2);
  CHECK_THAT(time.err, Contains("--time-column"));
}
