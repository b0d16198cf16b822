// cfddem-study through a real SLURM: the one-node cluster of .ci/slurm-up (a ctest fixture,
// and .ci/run). A two-run campaign, in a folder whose name is full of quotes and $(...), runs
// as a job array; one run is cancelled with scancel, lands in failed/ with the reason, is
// resubmitted alone and completes, and the other's result is never touched. Where the
// daemons cannot start the test says why and exits 77, which ctest reports as skipped.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

const fs::path kScratch = cfddem::test::scratch_folder("study-slurm");
const fs::path kDir = kScratch / "it's a \"dir\" $(touch pwned)";

std::string q(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

cfddem::test::CommandResult sh(const std::string& command) { return cfddem::test::run_command(command, kScratch); }
cfddem::test::CommandResult study(const std::string& args) { return sh(q(CFDDEM_STUDY_BIN) + " " + args); }

// Why this machine has no usable cluster, or "" when sinfo shows the node up.
std::string why_no_slurm() {
  const char* dir = std::getenv("CFDDEM_SLURM_DIR");
  const std::string why = dir ? cfddem::test::slurp(fs::path(dir) / "why-not") : "";
  if (!why.empty()) return ".ci/slurm-up: " + why;
  cfddem::test::CommandResult r{};
  for (int i = 0; i < 25; ++i) {
    r = sh("timeout 10 sinfo -h -o %T");
    if (r.exit_code != 0) break;
    if (r.out.rfind("idle", 0) == 0 || r.out.rfind("mixed", 0) == 0) return "";
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return r.exit_code == 0 ? "node not idle: " + r.out : "sinfo: " + (r.err.empty() ? "exit " + std::to_string(r.exit_code) : r.err);
}

json status() { return json::parse(study("status " + q(kDir / "out") + " --json").out).at("profiles").at("quick"); }

std::string state_of(const json& s, std::size_t run) { return s.at("runs").at(run).at("state").get<std::string>(); }

// Polls status until `ready` holds (60 s at most).
json wait_for(const std::function<bool(const json&)>& ready, const std::string& what) {
  json s;
  for (int i = 0; i < 300; ++i) {
    s = status();
    if (ready(s)) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  FAIL("timed out waiting for " << what << "; last status: " << s.dump(1));
  return s;
}

// Run 0 finishes at once; run 1 holds while `hold` exists (the fake solver's "hold").
fs::path write_campaign(const fs::path& hold) {
  fs::create_directories(kDir);
  std::ofstream(kDir / "scene.json") << R"({"domain": {"size": [0.09, 0.008, 0.5]}, "particles": {"diameter": 0.001545},
      "grid": {"cells": [25, 2, 139]}, "time": {"duration": 10}, "statistics": {"window": [5, 10]},
      "void_fraction": {"method": "exact"}, "fake": {"sleep": 0, "fail": false, "hold": ""}})";
  const json c{{"name", "tiny"}, {"base_scene", "scene.json"},
               {"axes", {{{"name", "hold"}, {"path", "/fake/hold"}, {"values", {"", hold.string()}}}}},
               {"profiles", {{"quick", {{"duration", 1.0}, {"statistics", {0.5, 1.0}}}}}}};
  std::ofstream(kDir / "tiny.json") << c.dump();
  return kDir / "tiny.json";
}

ino_t inode(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? st.st_ino : 0;
}

}  // namespace

TEST_CASE("a two-run campaign through SLURM, one run cancelled and resubmitted", "[study][slurm]") {
  const auto start = Clock::now();
  const fs::path hold = kDir / "hold";
  const auto c = write_campaign(hold);
  std::ofstream(hold) << "held\n";
  const std::string run = "run " + q(c) + " --out " + q(kDir / "out") + " --executor slurm --solver " +
                          q(FAKE_SOLVER_BIN) + " --time 00:05:00 --cpus-per-run 1 --json";
  const auto first = study(run);
  INFO(first.err);
  REQUIRE(first.exit_code == 0);
  const json submitted = json::parse(first.out);
  CHECK(submitted.at("submitted") == 2);
  const std::string job = submitted.at("job_id");

  wait_for([](const json& s) { return state_of(s, 0) == "finished" && state_of(s, 1) == "running"; },
           "run 0 finished and run 1 running");
  REQUIRE(sh("scancel " + job + "_1").exit_code == 0);
  const json cancelled = wait_for([](const json& s) { return state_of(s, 1) == "failed"; }, "run 1 cancelled");
  CHECK_THAT(cancelled.at("runs").at(1).at("diagnosis").get<std::string>(), Contains("CANCELLED"));

  const auto collected = study("collect " + q(kDir / "out"));
  CHECK(collected.exit_code == 1);
  CHECK_THAT(collected.err, Contains("1 run(s) failed"));
  const json landed = status();
  CHECK(state_of(landed, 0) == "done");
  CHECK(state_of(landed, 1) == "failed");
  const fs::path done0 = kDir / "out" / "quick" / "runs" / landed.at("runs").at(0).at("id").get<std::string>();
  REQUIRE(fs::exists(done0 / "summary.json"));
  CHECK(json::parse(cfddem::test::slurp(done0 / "run.json")).at("ok") == true);
  const ino_t kept = inode(done0 / "summary.json");

  fs::remove(hold);
  const auto again = study(run);
  REQUIRE(again.exit_code == 0);
  const json resubmitted = json::parse(again.out);
  CHECK(resubmitted.at("submitted") == 1);  // only the cancelled run
  CHECK(resubmitted.at("skipped") == 1);
  CHECK(resubmitted.at("job_id") != job);
  wait_for([](const json& s) { return state_of(s, 1) == "finished"; }, "the resubmitted run");
  CHECK(study("collect " + q(kDir / "out")).exit_code == 0);
  const json done = status();
  CHECK(done.at("counts").at("done") == 2);
  CHECK(inode(done0 / "summary.json") == kept);
  CHECK_FALSE(fs::exists(kDir / "out" / "quick" / "failed" / done.at("runs").at(1).at("id").get<std::string>()));
  for (const auto& p : fs::recursive_directory_iterator(kScratch)) CHECK(p.path().filename() != "pwned");
  std::cout << "tiny campaign through SLURM (submit, cancel, resubmit, collect): "
            << std::chrono::duration<double>(Clock::now() - start).count() << " s\n";
}

int main(int argc, char** argv) {
  const std::string why = why_no_slurm();
  if (!why.empty()) {
    std::cerr << "\n******** SLURM INTEGRATION TEST SKIPPED ********\n"
              << "no usable SLURM cluster (SLURM_CONF=" << (std::getenv("SLURM_CONF") ? std::getenv("SLURM_CONF") : "")
              << "): " << why << "\nstart one with `bash .ci/slurm-up` (root, Debian's slurm-wlm and munge)\n"
              << "************************************************\n";
    std::cout << "SKIPPED: " << why << "\n";
    return 77;
  }
  return Catch::Session().run(argc, argv);
}
