// An adaptive profile through cfddem-study and the real solver (the small bed): each run goes on
// from its own state until its precision targets are met or its maximum duration is reached, and
// says which in adaptive.json.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <vector>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

const cfddem::test::Scratch scratch_folder{"adaptive-campaign"};
const fs::path& scratch() { return scratch_folder.dir(); }
using cfddem::test::kScenes;
using cfddem::test::slurp;

cfddem::test::CommandResult shell(const std::string& command) { return scratch_folder.shell(command); }

fs::path write_campaign(const json& profiles, double checkpoint_every = 0) {
  json scene = json::parse(slurp(kScenes / "small_bed.json"));
  if (checkpoint_every > 0) scene["output"]["checkpoint_every"] = checkpoint_every;
  std::ofstream(scratch() / "bed_scene.json") << scene.dump(2);
  const json campaign{{"name", "adaptive"},
                      {"base_scene", "bed_scene.json"},
                      {"axes", {{{"name", "method"}, {"path", "/void_fraction/method"}, {"values", {"pcm", "exact"}}}}},
                      {"profiles", profiles}};
  std::ofstream(scratch() / "adaptive.json") << campaign.dump();
  return scratch() / "adaptive.json";
}

std::string study_run(const fs::path& campaign, const std::string& profile, const fs::path& out) {
  return "'" CFDDEM_STUDY_BIN "' run '" + campaign.string() + "' --profile " + profile + " --out '" + out.string() +
         "' --jobs 2 --solver '" CFDDEM_BIN "' --json";
}

// Kills the process group of `pid` with SIGKILL as soon as some staging folder under `staging`
// satisfies `ready` (or after 120 s); reaps it.
template <class Ready>
void kill_when_staged(pid_t pid, const fs::path& staging, Ready ready) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  const auto any_ready = [&] {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(staging, ec))
      if (ready(e.path())) return true;
    return false;
  };
  while (!any_ready() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(-pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
}

}  // namespace

TEST_CASE("an adaptive profile's runs go on until their targets are met, or to their maximum", "[study][cli][adaptive]") {
  const json profile_base{{"duration", 0.02}, {"statistics", {0.005, 0.02}}, {"max_duration", 0.04}, {"step", 0.01}};
  json loose = profile_base, tight = profile_base;
  // 30 samples in the first window give the 5 mm pressure's mean to 2-32 % (measured): met at once.
  loose["until"] = {{"pressure_z5mm.mean", 0.5}};
  tight["until"] = {{"pressure_z5mm.mean", 1e-6}, {"pressure_z20mm.sd", 1e-6}};  // met by none
  const auto campaign = write_campaign({{"loose", loose}, {"tight", tight}});
  const fs::path out = scratch() / "campaign";
  for (const auto& [profile, durations] : {std::pair<std::string, std::vector<double>>{"loose", {0.02}},
                                           std::pair<std::string, std::vector<double>>{"tight", {0.02, 0.03, 0.04}}}) {
    const auto r = shell(study_run(campaign, profile, out));
    INFO(profile << ": " << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(json::parse(r.out).at("done") == 2);
    for (const auto& entry : fs::directory_iterator(out / profile / "runs")) {
      const json adaptive = json::parse(slurp(entry.path() / "adaptive.json"));
      const json summary = json::parse(slurp(entry.path() / "summary.json"));
      INFO(entry.path());
      REQUIRE(adaptive.at("durations").size() == durations.size());
      for (std::size_t i = 0; i < durations.size(); ++i) CHECK(adaptive.at("durations")[i].get<double>() == Approx(durations[i]));
      CHECK(summary.at("simulated_seconds").get<double>() == Approx(durations.back()));
      CHECK(summary.at("statistics_window") == json::array({0.005, durations.back()}));
      CHECK_THAT(adaptive.at("stopped").get<std::string>(),
                 Contains(profile == "loose" ? "every precision target met" : "maximum duration 0.04 s reached"));
      for (const auto& t : adaptive.at("targets")) CHECK(t.at("met") == (profile == "loose"));
    }
  }
  // Rerun: every run is done, none is extended again.
  const auto again = shell(study_run(campaign, "tight", out));
  CHECK(json::parse(again.out).at("skipped") == 2);
}

TEST_CASE("an adaptive profile is checked before any run", "[study][cli][adaptive][bad-input]") {
  const json ok{{"duration", 0.01}, {"statistics", {0.005, 0.01}}, {"max_duration", 0.03}, {"step", 0.01},
                {"until", {{"pressure_z5mm.mean", 0.1}}}};
  struct Case {
    const char* name;
    json profile;
    const char* says;
  };
  json short_window = ok, early_max = ok, bad_key = ok, bad_stop = ok, stray_below = ok,
       lonely_step = json{{"duration", 0.01}, {"statistics", {0.005, 0.01}}, {"step", 0.01}};
  bad_stop["stop_when_above"] = {{"psi_m", "high"}};
  stray_below["stop_when_below"] = {{"pressure_z45mm.sd", 1.0}};  // not a target of "until"
  short_window["statistics"] = {0.005, 0.008};
  early_max["max_duration"] = 0.01;
  bad_key["until"] = {{"pressure_z5mm.median", 0.1}};
  for (const Case& c : {Case{"window", short_window, "must end at the duration"}, Case{"max", early_max, "max_duration"},
                        Case{"key", bad_key, "mean, sd, frequency, q995"}, Case{"step", lonely_step, "add \"until\""},
                        Case{"stop", bad_stop, "stop_when_above.psi_m"},
                        Case{"below", stray_below, "stop_when_below.pressure_z45mm.sd"}}) {
    const auto campaign = write_campaign({{"p", c.profile}});
    const fs::path out = scratch() / (std::string("refused_") + c.name);
    const auto r = shell(study_run(campaign, "p", out));
    INFO(c.name << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(c.says));
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("an adaptive profile on SLURM: its tasks extend themselves as the local runs do", "[study][cli][adaptive][slurm]") {
  json tight{{"duration", 0.02}, {"statistics", {0.005, 0.02}}, {"max_duration", 0.04}, {"step", 0.01},
             {"until", {{"pressure_z5mm.mean", 1e-6}}}};
  const auto campaign = write_campaign({{"tight", tight}});
  const fs::path local = scratch() / "slurm_vs_local", cluster = scratch() / "slurm_cluster";
  REQUIRE(shell(study_run(campaign, "tight", local)).exit_code == 0);
  const auto dry = shell("'" CFDDEM_STUDY_BIN "' run '" + campaign.string() + "' --profile tight --out '" + cluster.string() +
                         "' --executor slurm --dry-run --solver '" CFDDEM_BIN "' --json");
  INFO(dry.err);
  REQUIRE(dry.exit_code == 0);
  const fs::path script = json::parse(dry.out).at("script").get<std::string>();
  CHECK_THAT(slurp(script), Contains("run-task"));
  // The array's two tasks, run by hand as the nodes would, then landed.
  for (int task = 0; task < 2; ++task)
    CHECK(shell("cd '" + script.parent_path().string() + "' && SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " bash job.sh")
              .exit_code == 0);
  REQUIRE(shell("'" CFDDEM_STUDY_BIN "' collect '" + cluster.string() + "'").exit_code == 0);
  for (const auto& entry : fs::directory_iterator(local / "tight" / "runs")) {
    const fs::path there = cluster / "tight" / "runs" / entry.path().filename();
    INFO(there);
    REQUIRE(fs::exists(there / "adaptive.json"));
    CHECK(json::parse(slurp(there / "adaptive.json")).at("durations") == json::array({0.02, 0.03, 0.04}));
    CHECK(slurp(there / "series.csv") == slurp(entry.path() / "series.csv"));
  }
}

TEST_CASE("an adaptive run killed between or during its extensions goes on from there, bit for bit",
          "[study][cli][adaptive][resume]") {
  // Extended twice (0.02 -> 0.03 -> 0.04 s), a checkpoint every 0.002 s. "between": the first
  // segment kept its state and no checkpoint sits beside it (its own was removed as it ended; the
  // extension has written none yet). "during": an extension's checkpoint beside that state. The
  // first segment's last checkpoint also sits beside the fresh state.bin for the moment before its
  // summary is written, so "during" asks that the folder's scene be an extension's (longer).
  json tight{{"duration", 0.02}, {"statistics", {0.005, 0.02}}, {"max_duration", 0.04}, {"step", 0.01},
             {"until", {{"pressure_z5mm.mean", 1e-6}}}};
  const auto campaign = write_campaign({{"tight", tight}}, 0.002);
  const fs::path whole = scratch() / "resume_whole";
  REQUIRE(shell(study_run(campaign, "tight", whole)).exit_code == 0);
  const auto kept_state = [](const fs::path& f) {
    return fs::exists(f / "state.bin") && !fs::exists(f / "checkpoint.bin");
  };
  const auto mid_extension = [](const fs::path& f) {
    if (!fs::exists(f / "state.bin") || !fs::exists(f / "checkpoint.bin") || fs::exists(f / "summary.json"))
      return false;
    const json scene = json::parse(slurp(f / "resolved_scene.json"), nullptr, false);
    return !scene.is_discarded() && scene.at("time").at("duration").get<double>() > 0.02 + 1e-9;
  };
  for (const auto& [name, ready] : {std::pair<std::string, std::function<bool(const fs::path&)>>{"between", kept_state},
                                    std::pair<std::string, std::function<bool(const fs::path&)>>{"during", mid_extension}}) {
    const fs::path out = scratch() / ("resume_" + name);
    // The kill is checked after it landed, since the run may move on between the look and the
    // signal; one that landed elsewhere tests nothing and is tried again from an empty folder.
    const auto killed_where_meant = [&, &ready = ready] {
      fs::remove_all(out);
      kill_when_staged(cfddem::test::start_detached(study_run(campaign, "tight", out)), out / "tight" / "staging", ready);
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(out / "tight" / "staging", ec))
        if (ready(e.path())) return true;
      return false;
    };
    bool caught = false;  // else the kill came too late to test anything
    for (int attempt = 0; attempt < 3 && !caught; ++attempt) caught = killed_where_meant();
    REQUIRE(caught);
    // A line in the killed folders' logs: found in the landed runs, they went on in those folders
    // rather than starting again (which would land the same bytes, only later).
    std::set<std::string> resumable;  // run ids whose killed folder holds something to go on from
    for (const auto& e : fs::directory_iterator(out / "tight" / "staging")) {
      if (fs::exists(e.path() / "state.bin") || fs::exists(e.path() / "checkpoint.bin"))
        resumable.insert(e.path().stem().string());  // "<id>.<pid>"
      std::ofstream(e.path() / "log.txt", std::ios::app) << "killed by the test\n";
    }
    const auto resumed = shell(study_run(campaign, "tight", out));
    INFO(name << ": " << resumed.err);
    REQUIRE(resumed.exit_code == 0);
    CHECK(json::parse(resumed.out).at("failed") == 0);
    for (const auto& entry : fs::directory_iterator(whole / "tight" / "runs")) {
      const fs::path there = out / "tight" / "runs" / entry.path().filename();
      INFO(there);
      REQUIRE(fs::exists(there / "adaptive.json"));
      CHECK(json::parse(slurp(there / "adaptive.json")).at("durations") == json::array({0.02, 0.03, 0.04}));
      CHECK(slurp(there / "series.csv") == slurp(entry.path() / "series.csv"));
      if (resumable.count(entry.path().filename().string()) > 0)
        CHECK_THAT(slurp(there / "log.txt"), Contains("killed by the test"));
    }
  }
}

TEST_CASE("a finished adaptive run that today's rule would not have stopped goes on in its own folder",
          "[study][cli][adaptive][reuse]") {
  // A frequency target of the widest width: met only from eight segments (analysis::kFewestSegmentsToStop).
  const json profile{{"duration", 0.02}, {"statistics", {0.005, 0.02}}, {"max_duration", 0.04}, {"step", 0.01},
                     {"until", {{"pressure_z5mm.frequency", 1.0}}}};
  const auto campaign = write_campaign({{"freq", profile}});
  const fs::path whole = scratch() / "short_whole", older = scratch() / "short_older";
  fs::remove_all(older);
  const auto first_run = shell(study_run(campaign, "freq", whole));
  INFO(first_run.err);
  REQUIRE(first_run.exit_code == 0);
  fs::copy(whole, older, fs::copy_options::recursive);
  // One run as an older runner would have left it: its first segment alone, stopped there on a
  // frequency read from four segments, its state kept. The other run is today's, finished.
  std::vector<fs::path> runs;
  for (const auto& e : fs::directory_iterator(older / "freq" / "runs")) runs.push_back(e.path());
  std::sort(runs.begin(), runs.end());
  REQUIRE(runs.size() == 2);
  const fs::path stale = runs[0], today = runs[1];
  const fs::path first = scratch() / "short_first_segment";
  fs::remove_all(first);
  REQUIRE(shell("'" CFDDEM_BIN "' run '" + (stale / "scene.json").string() + "' --out '" + first.string() +
                "' --keep-state --threads 1")
              .exit_code == 0);
  for (const char* f : {"series.csv", "summary.json", "state.bin", "resolved_scene.json"})
    fs::copy_file(first / f, stale / f, fs::copy_options::overwrite_existing);
  json record = json::parse(slurp(stale / "adaptive.json"));
  record["durations"] = {0.02};
  record["stopped"] = "every precision target met";
  record["targets"] = {{{"target", "pressure_z5mm.frequency"}, {"met", true}, {"effective_samples", 4}}};
  std::ofstream(stale / "adaptive.json") << record.dump();
  std::ofstream(stale / "log.txt", std::ios::app) << "stopped by an older runner\n";
  const std::string today_series = slurp(today / "series.csv");

  const auto again = shell(study_run(campaign, "freq", older));
  INFO(again.err);
  REQUIRE(again.exit_code == 0);
  CHECK_THAT(again.err, Contains("in this folder") && Contains("fewer than the 8 segments"));
  const fs::path landed = older / "freq" / "runs" / stale.filename();
  const fs::path uninterrupted = whole / "freq" / "runs" / stale.filename();
  REQUIRE(fs::exists(landed / "adaptive.json"));
  // It went on from its kept end, in its folder, to what the uninterrupted run computed, bit for bit.
  CHECK(json::parse(slurp(landed / "adaptive.json")).at("durations") ==
        json::parse(slurp(uninterrupted / "adaptive.json")).at("durations"));
  CHECK(slurp(landed / "series.csv") == slurp(uninterrupted / "series.csv"));
  CHECK_THAT(slurp(landed / "log.txt"), Contains("stopped by an older runner"));
  const json run = json::parse(slurp(landed / "run.json"));
  CHECK(run.at("continued_from").at("folder") == older.string());
  CHECK(run.at("continued_from").at("run") == stale.filename().string());
  // The run today's rule stopped is left as it was.
  CHECK(slurp(today / "series.csv") == today_series);
  CHECK_FALSE(json::parse(slurp(today / "run.json")).contains("continued_from"));
  CHECK_FALSE(fs::exists(older / "freq" / "staging"));
}
