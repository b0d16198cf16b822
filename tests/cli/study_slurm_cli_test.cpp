// cfddem-study's SLURM executor where no cluster is needed: --dry-run writes the job script
// and stages the runs without submitting; bad options and run ids are refused with exit 2
// before anything is written; a missing sbatch is a run failure that records nothing.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

const fs::path kDir = cfddem::test::scratch_folder("study-slurm-cli");

cfddem::test::CommandResult study(const std::string& args) {
  return cfddem::test::run_command("'" CFDDEM_STUDY_BIN "' " + args, kDir);
}

fs::path write_campaign(const std::string& name, const std::string& axis_name) {
  std::ofstream(kDir / "scene.json") << R"({"domain": {"size": [0.09, 0.008, 0.5]},
      "particles": {"diameter": 0.001545, "initial": {"pour": {"count": 100}}},
      "grid": {"cells": [25, 2, 139]}, "time": {"duration": 10}, "statistics": {"window": [5, 10]},
      "void_fraction": {"method": "exact"}})";
  const json c{{"name", name}, {"base_scene", "scene.json"},
               {"axes", {{{"name", axis_name}, {"path", "/void_fraction/method"}, {"values", {"pcm", "exact"}}}}},
               {"profiles", {{"quick", {{"duration", 1.0}, {"statistics", {0.5, 1.0}}}}}}};
  std::ofstream(kDir / (name + ".json")) << c.dump();
  return kDir / (name + ".json");
}

std::string slurm_run(const fs::path& c, const fs::path& out, const std::string& more) {
  return "run '" + c.string() + "' --out '" + out.string() + "' --executor slurm --solver /opt/cfddem/bin/cfddem " + more;
}

}  // namespace

TEST_CASE("a dry run writes the job script and stages the runs without submitting", "[study][cli][slurm]") {
  const auto c = write_campaign("dry", "method");
  const fs::path out = kDir / "dry_out";
  const auto r = study(slurm_run(c, out, "--dry-run --partition batch --time 02:00:00 --cpus-per-run 4 "
                                         "--sbatch-arg=--account=bed --json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const json t = json::parse(r.out);
  CHECK(t.at("submitted") == 2);
  CHECK(t.at("job_id") == "");
  const fs::path slurm = out / "quick" / "slurm";
  CHECK(t.at("script") == (slurm / "submit-1" / "job.sh").string());
  const std::string script = cfddem::test::slurp(slurm / "submit-1" / "job.sh");
  CHECK_THAT(script, Contains("#SBATCH --array=0-1\n") && Contains("#SBATCH --partition=batch\n") &&
                         Contains("#SBATCH --time=02:00:00\n") && Contains("#SBATCH --cpus-per-task=4\n") &&
                         Contains("#SBATCH --account=bed\n") && Contains("'/opt/cfddem/bin/cfddem' run"));
  const json subs = json::parse(cfddem::test::slurp(slurm / "submissions.json")).at("submissions");
  REQUIRE(subs.size() == 1);
  CHECK(subs[0].at("job_id").is_null());
  for (const auto& id : subs[0].at("runs")) {
    CHECK(fs::exists(slurm / "submit-1" / id.get<std::string>() / "scene.json"));
  }
  const json s = json::parse(study("status '" + out.string() + "' --json").out).at("profiles").at("quick");
  CHECK(s.at("counts").at("pending") == 2);
  CHECK(s.at("runs").at(0).at("batch") == "job script written, not submitted by cfddem-study");
  CHECK(study("collect '" + out.string() + "'").exit_code == 0);

  // A second dry run replaces the unsubmitted staging.
  REQUIRE(study(slurm_run(c, out, "--dry-run")).exit_code == 0);
  CHECK(fs::exists(slurm / "submit-2" / "job.sh"));
  CHECK_FALSE(fs::exists(slurm / "submit-1" / subs[0].at("runs")[0].get<std::string>()));
}

TEST_CASE("bad SLURM options and run ids are refused with exit 2, nothing written", "[study][cli][slurm][bad-input]") {
  const auto c = write_campaign("opts", "method");
  const fs::path out = kDir / "bad_out";
  const auto refused = [&](const std::string& run, const std::string& message) {
    const auto r = study(run);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(message));
    CHECK_FALSE(fs::exists(out));
  };
  refused(slurm_run(c, out, "--time 1h"), "--time: '1h' must be HH:MM:SS");
  refused(slurm_run(c, out, "'--sbatch-arg=--comment=a b'"), "--sbatch-arg: '--comment=a b' must be one sbatch option");
  refused(slurm_run(c, out, "--sbatch-arg=--array=0-9"), "sets --array");
  refused(slurm_run(c, out, "--cpus-per-run 0"), "--cpus-per-run");
  refused(slurm_run(c, out, "--jobs 2"), "--jobs: '2' is for --executor local");
  refused("run '" + c.string() + "' --out '" + out.string() + "' --partition batch", "--partition: 'given' needs --executor slurm");
  refused("run '" + c.string() + "' --out '" + out.string() + "' --dry-run", "needs --executor slurm");
  refused(slurm_run(write_campaign("ids", "the method"), out, "--dry-run"), "run id: 'the method-pcm");
  CHECK(study("collect '" + (kDir / "nothing").string() + "'").exit_code == 2);
}

TEST_CASE("without sbatch the run fails with exit 1 and records no submission", "[study][cli][slurm]") {
  const auto c = write_campaign("nosbatch", "method");
  const fs::path out = kDir / "nosbatch_out";
  const auto r = cfddem::test::run_command("env PATH=/nonexistent '" CFDDEM_STUDY_BIN "' " + slurm_run(c, out, ""), kDir);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Contains("sbatch not found"));
  const json subs = json::parse(cfddem::test::slurp(out / "quick" / "slurm" / "submissions.json")).at("submissions");
  CHECK(subs.empty());
  CHECK_FALSE(fs::exists(out / "quick" / "slurm" / "submit-1"));
}
