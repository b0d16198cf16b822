// `cfddem run --restart`: a run killed at a random moment after a checkpoint continues from it
// and writes exactly what the uninterrupted run writes, bit for bit, whatever the thread counts; a checkpoint
// that is missing, damaged or of another scene is refused with exit 2, leaving the folder as it was.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

const fs::path& scratch() {
  static const fs::path dir = cfddem::test::scratch_folder("restart");
  return dir;
}
const fs::path kScenes = fs::path(CFDDEM_SOURCE_DIR) / "solver" / "scenes";

using cfddem::test::slurp;

cfddem::test::CommandResult shell(const std::string& command) { return cfddem::test::run_command(command, scratch()); }

std::string run_args(const fs::path& scene, const fs::path& out, int threads = 1) {
  return "'" CFDDEM_BIN "' run '" + scene.string() + "' --out '" + out.string() + "' --threads " + std::to_string(threads);
}

// The small bed for 0.04 s with a checkpoint every 0.005 s (50 fluid steps).
fs::path checkpointed_scene(const std::string& name, double duration = 0.04) {
  json scene = json::parse(slurp(kScenes / "small_bed.json"));
  scene["time"]["duration"] = duration;
  scene["statistics"]["window"] = {0.01, duration};
  scene["output"]["checkpoint_every"] = 0.005;
  const fs::path file = scratch() / (name + ".json");
  std::ofstream(file) << scene.dump(2);
  return file;
}

// Kills the run with SIGKILL as soon as `file` exists (or after 60 s).
void kill_when_file_appears(pid_t pid, const fs::path& file) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(file) && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(-pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
}

// summary.json without what depends on the wall clock.
json physics_of(json summary) {
  // Counts of this process, not of the run: its wall time and how often its particles outran the skins.
  for (const char* key : {"wall_seconds", "particle_steps_per_second", "wall_seconds_by_part", "neighbour_list_builds"})
    summary.erase(key);
  return summary;
}

}  // namespace

TEST_CASE("a run killed after a checkpoint restarts and ends bit for bit as the uninterrupted run", "[run][cli][restart]") {
  const fs::path scene = checkpointed_scene("killed");
  const fs::path whole = scratch() / "whole", killed = scratch() / "killed";
  REQUIRE(shell(run_args(scene, whole)).exit_code == 0);
  CHECK_FALSE(fs::exists(whole / "checkpoint.bin"));  // a finished run keeps no checkpoint

  // Killed on two threads and restarted on three: the thread count changes no arithmetic.
  kill_when_file_appears(cfddem::test::start_detached(run_args(scene, killed, 2)), killed / "checkpoint.bin");
  REQUIRE(fs::exists(killed / "checkpoint.bin"));
  REQUIRE_FALSE(fs::exists(killed / "summary.json"));  // else the kill came too late to test anything
  const std::string torn = slurp(killed / "series.csv");
  CHECK(torn.back() == '\n');  // whole rows only
  const auto restarted = shell(run_args(scene, killed, 3) + " --restart --json");
  INFO(restarted.err);
  REQUIRE(restarted.exit_code == 0);
  CHECK(slurp(killed / "series.csv") == slurp(whole / "series.csv"));
  CHECK(physics_of(json::parse(slurp(killed / "summary.json"))) == physics_of(json::parse(slurp(whole / "summary.json"))));
  CHECK(json::parse(restarted.out) == json::parse(slurp(killed / "summary.json")));
  CHECK_FALSE(fs::exists(killed / "checkpoint.bin"));
}

TEST_CASE("a restart with another scene or a damaged checkpoint is refused and changes nothing", "[run][cli][restart][bad-input]") {
  const fs::path scene = checkpointed_scene("first");
  const fs::path out = scratch() / "refused";
  fs::remove_all(out);  // Catch runs the case once per section
  kill_when_file_appears(cfddem::test::start_detached(run_args(scene, out)), out / "checkpoint.bin");
  REQUIRE(fs::exists(out / "checkpoint.bin"));
  // A killed run has often flushed rows past its last checkpoint; a restart would cut them off, a
  // refused one must not. One more row makes that case certain, not a matter of timing.
  std::ofstream(out / "series.csv", std::ios::app) << "0.99,1.2\n";
  const std::string series = slurp(out / "series.csv"), checkpoint = slurp(out / "checkpoint.bin");

  SECTION("another scene: the first value that differs is named") {
    const auto r = shell(run_args(checkpointed_scene("longer", 0.06), out) + " --restart");
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_THAT(r.err, Contains("/statistics/window/1") || Contains("/time/duration"));
    CHECK_THAT(r.err, Contains("restart with the same scene"));
  }
  SECTION("a truncated checkpoint") {
    std::ofstream(out / "checkpoint.bin", std::ios::binary) << checkpoint.substr(0, checkpoint.size() / 2);
    const auto r = shell(run_args(scene, out) + " --restart");
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_THAT(r.err, Contains("checkpoint.bin") && Contains("truncated"));
  }
  SECTION("a checkpoint with one byte changed, in the scene text, the middle or the last value") {
    // The seal is the last 20 bytes; checkpoint.size() - 21 is the last byte of the state itself.
    for (const std::size_t at : {std::size_t{40}, checkpoint.size() / 2, checkpoint.size() - 21}) {
      std::string flipped = checkpoint;
      flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
      std::ofstream(out / "checkpoint.bin", std::ios::binary) << flipped;
      const auto r = shell(run_args(scene, out) + " --restart");
      CHECK(r.exit_code == 2);
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      CHECK_THAT(r.err, Contains("checkpoint.bin") && Contains("a byte has changed"));
    }
  }
  SECTION("no checkpoint at all") {
    fs::remove(out / "checkpoint.bin");
    const auto r = shell(run_args(scene, out) + " --restart");
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_THAT(r.err, Contains("--restart") && Contains("no readable checkpoint.bin"));
  }
  CHECK(slurp(out / "series.csv") == series);
  CHECK_FALSE(fs::exists(out / "summary.json"));
}

TEST_CASE("a campaign killed during a run continues that run from its checkpoint", "[run][cli][study][restart]") {
  const fs::path scene = checkpointed_scene("campaign_scene");
  const json campaign{{"name", "restart"},
                      {"base_scene", scene.filename().string()},
                      {"axes", {{{"name", "method"}, {"path", "/void_fraction/method"}, {"values", {"exact"}}}}},
                      {"profiles", {{"quick", {{"duration", 0.04}, {"statistics", {0.01, 0.04}}}}}}};
  std::ofstream(scratch() / "restart.json") << campaign.dump();
  const fs::path out = scratch() / "campaign";
  const std::string study = "'" CFDDEM_STUDY_BIN "' run '" + (scratch() / "restart.json").string() + "' --out '" +
                            out.string() + "' --jobs 1 --solver '" CFDDEM_BIN "'";
  const pid_t pid = cfddem::test::start_detached(study);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  fs::path checkpoint;
  while (checkpoint.empty() && std::chrono::steady_clock::now() < until) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out / "quick" / "staging", ec))
      if (fs::exists(e.path() / "checkpoint.bin")) checkpoint = e.path() / "checkpoint.bin";
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(-pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  REQUIRE_FALSE(checkpoint.empty());
  REQUIRE(fs::exists(checkpoint));

  const auto again = shell(study + " --json");
  INFO(again.err);
  REQUIRE(again.exit_code == 0);
  CHECK(json::parse(again.out).at("done") == 1);
  fs::path run;
  for (const auto& e : fs::directory_iterator(out / "quick" / "runs")) run = e.path();
  CHECK_THAT(slurp(run / "log.txt"), Contains("restarting from"));
  CHECK_FALSE(fs::exists(run / "checkpoint.bin"));
  // The continued run wrote what an uninterrupted run of the same scene writes.
  const fs::path whole = scratch() / "campaign_whole";
  REQUIRE(shell(run_args(run / "scene.json", whole)).exit_code == 0);
  CHECK(slurp(run / "series.csv") == slurp(whole / "series.csv"));
}

TEST_CASE("a run that blows up mid-way stops with a diagnosis, keeps its results and restarts from its last checkpoint",
          "[run][cli][restart][divergence]") {
  // The inlet ramps to 120 m/s (an inlet Courant number of 4, which the scene checks admit): some
  // steps in, the plug flow U / eps in the bed crosses more than the Courant guard's 5 cells per step.
  json scene = json::parse(slurp(kScenes / "small_bed.json"));
  scene["gas"]["inlet_velocity"] = 120.0;
  scene["gas"]["inlet_ramp"] = 0.01;
  scene["output"]["checkpoint_every"] = 0.001;
  const fs::path file = scratch() / "blow_up.json", out = scratch() / "blow_up";
  std::ofstream(file) << scene.dump(2);
  const auto first = shell(run_args(file, out));
  CHECK(first.exit_code == 1);
  const std::string last_line = first.err.substr(first.err.rfind('\n', first.err.size() - 2) + 1);
  CHECK_THAT(last_line, Contains("diverged in fluid step") && Contains("max |u| dt/dx") &&
                            Contains("courant_limit") && Contains("the last checkpoint (fluid step"));
  CHECK(fs::exists(out / "series.csv"));
  CHECK(fs::exists(out / "checkpoint.bin"));
  CHECK_FALSE(fs::exists(out / "summary.json"));

  const auto again = shell(run_args(file, out) + " --restart");
  CHECK(again.exit_code == 1);
  CHECK_THAT(again.err, Contains("restarting from"));
  const std::string again_last = again.err.substr(again.err.rfind('\n', again.err.size() - 2) + 1);
  CHECK(again_last == last_line);  // the same step fails the same way: the restart continued the same run
}

TEST_CASE("a particle thrown out of the grid in the first step is a divergence (exit 1), not bad input",
          "[run][cli][divergence]") {
  // The bed file itself is valid (a particle inside the box, moving up at 1 km/s): what fails is the run.
  const fs::path bed = scratch() / "fast_bed.csv", file = scratch() / "fast_bed.json", out = scratch() / "fast_bed";
  std::ofstream(bed) << "id,x,y,z,radius,density,vx,vy,vz\n1,0.012,0.003,0.01,0.0007725,1150,0,0,1000\n";
  json scene = json::parse(slurp(kScenes / "small_bed.json"));
  scene["particles"]["initial"] = {{"bed_file", bed.string()}};
  std::ofstream(file) << scene.dump(2);
  const auto r = shell(run_args(file, out));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Contains("diverged in fluid step 1 (t = 0 s to 0.0001 s)") && Contains("particles[0]"));
  CHECK(fs::exists(out / "resolved_scene.json"));
  CHECK_FALSE(fs::exists(out / "summary.json"));
}

TEST_CASE("a write that fails mid-run (file size limit, as on a full disk) stops with the file and the reason", "[run][cli][disk]") {
  const fs::path scene = checkpointed_scene("full_disk");
  const fs::path out = scratch() / "full_disk";
  // 100 blocks of 512 bytes: series.csv and the scene fit, the first checkpoint does not. SIGXFSZ
  // ignored, so the write fails with EFBIG as a full disk fails with ENOSPC.
  const auto r = shell("trap '' XFSZ; ulimit -f 100; " + run_args(scene, out));
  CHECK(r.exit_code == 1);
  const std::string last = r.err.substr(r.err.rfind('\n', r.err.size() - 2) + 1);
  CHECK_THAT(last, Contains("cannot write") && Contains("checkpoint.bin") && Contains("File too large"));
  CHECK_FALSE(fs::exists(out / "checkpoint.bin"));
  CHECK_FALSE(fs::exists(out / "summary.json"));
  for (const auto& e : fs::directory_iterator(out)) {
    INFO(e.path());
    CHECK((e.path().filename() == "resolved_scene.json" || e.path().filename() == "series.csv"));  // no temporaries
  }
  CHECK(slurp(out / "series.csv").back() == '\n');
}
