// `cfddem-study run --reuse-from`: a pending run that a finished run of another campaign folder
// repeats exactly is copied, not run; and the copy holds the bytes this campaign would have
// computed (the solver is deterministic), which a fresh run of the same profile shows.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

const cfddem::test::Scratch scratch_folder{"reuse-campaign"};
const fs::path& scratch() { return scratch_folder.dir(); }
using cfddem::test::kScenes;
using cfddem::test::slurp;

cfddem::test::CommandResult shell(const std::string& command) { return scratch_folder.shell(command); }

// A campaign named `name` over the small bed's two void-fraction methods.
fs::path write_campaign(const std::string& name, const json& profiles) {
  std::ofstream(scratch() / "bed_scene.json") << slurp(kScenes / "small_bed.json");
  const json campaign{{"name", name},
                      {"base_scene", "bed_scene.json"},
                      {"axes", {{{"name", "method"}, {"path", "/void_fraction/method"}, {"values", {"pcm", "exact"}}}}},
                      {"profiles", profiles}};
  const fs::path file = scratch() / (name + ".json");
  std::ofstream(file) << campaign.dump();
  return file;
}

std::string study_run(const fs::path& campaign, const std::string& profile, const fs::path& out,
                      const std::string& extra = "") {
  return "'" CFDDEM_STUDY_BIN "' run '" + campaign.string() + "' --profile " + profile + " --out '" + out.string() +
         "' --jobs 2 --solver '" CFDDEM_BIN "' --json " + extra;
}

// Adaptive rules: extended 0.01 s at a time from 0.02 s to `max` s; `tight` targets are met by
// none, loose ones at the first end (adaptive_campaign_cli_test.cpp measured both).
json adaptive(double max, bool tight) {
  return {{"duration", 0.02}, {"statistics", {0.005, 0.02}}, {"max_duration", max}, {"step", 0.01},
          {"until", {{"pressure_z5mm.mean", tight ? 1e-6 : 0.5}}}};
}

}  // namespace

TEST_CASE("reused runs: a run another folder repeats exactly is copied from there, bit for bit what it would compute",
          "[study][cli][reuse]") {
  const fs::path donors = scratch() / "donor_out";
  const auto donor = write_campaign("donor", {{"tight", adaptive(0.03, true)}, {"loose", adaptive(0.04, false)}});
  for (const char* profile : {"tight", "loose"}) REQUIRE(shell(study_run(donor, profile, donors)).exit_code == 0);

  // The same rules and maximum (tight, run to 0.03 s), and targets met at 0.02 s within a maximum of
  // 0.03 s (loose): copied. A maximum of 0.04 s where the donor stopped at its 0.03 s: continued
  // from the donor's final state, so computed here from 0.03 s on.
  const auto taker = write_campaign("taker", {{"same", adaptive(0.03, true)},
                                              {"met", adaptive(0.03, false)},
                                              {"longer", adaptive(0.04, true)}});
  const fs::path out = scratch() / "taker_out";
  for (const auto& [profile, reused] : {std::pair<std::string, int>{"same", 2}, {"met", 2}, {"longer", 0}}) {
    const auto r = shell(study_run(taker, profile, out, "--reuse-from '" + donors.string() + "'"));
    INFO(profile << ": " << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(json::parse(r.out).at("reused") == reused);
    CHECK(json::parse(r.out).at("done") == 2 - reused);
    for (const auto& e : fs::directory_iterator(out / profile / "runs")) {
      const json run = json::parse(slurp(e.path() / "run.json"));
      CHECK(run.at("id") == e.path().filename().string());
      CHECK(run.contains("reused_from") == (reused > 0));
      CHECK(run.contains("continued_from") == (reused == 0));
      const json& origin = run.contains("reused_from") ? run.at("reused_from") : run.at("continued_from");
      const fs::path from = donors / origin.at("profile").get<std::string>() / "runs" / origin.at("run").get<std::string>();
      CHECK_FALSE(fs::exists(e.path() / "continued_from.json"));
      if (reused == 0) {
        CHECK_THAT(r.err, Contains("continue " + run.at("id").get<std::string>()));
        CHECK(origin.at("profile") == "tight");
        // The donor's log goes on, not a new one: the run was not started again.
        const std::string log = slurp(e.path() / "log.txt");
        const std::string donor_log = slurp(from / "log.txt");
        CHECK(log.size() > donor_log.size());
        CHECK(log.compare(0, donor_log.size(), donor_log) == 0);
        CHECK(json::parse(slurp(e.path() / "adaptive.json")).at("durations").size() == 3);  // 0.02, 0.03, 0.04 s
        continue;
      }
      CHECK_THAT(r.err, Contains("reused   " + run.at("id").get<std::string>()));
      CHECK(run.at("wall_seconds") == 0.0);
      CHECK(slurp(e.path() / "series.csv") == slurp(from / "series.csv"));
      CHECK_FALSE(fs::exists(e.path() / "state.bin"));
    }
  }
  // The status counts no wall time for the copies; their donors' time is in reused_from.
  const json status = json::parse(shell("'" CFDDEM_STUDY_BIN "' status '" + out.string() + "' --json").out);
  const auto& same = status.at("profiles").at("same");
  CHECK(same.at("run_hours").at("spent") == 0.0);
  for (const auto& r : same.at("runs")) CHECK(r.at("reused_from").at("wall_seconds").get<double>() > 0);
  // What the campaign computes itself without --reuse-from: the very bytes it copied, and those it
  // continued.
  const fs::path fresh = scratch() / "fresh_out";
  for (const char* profile : {"same", "longer"}) {
    REQUIRE(shell(study_run(taker, profile, fresh)).exit_code == 0);
    for (const auto& e : fs::directory_iterator(fresh / profile / "runs")) {
      INFO(e.path());
      const fs::path taken = out / profile / "runs" / e.path().filename();
      CHECK(slurp(e.path() / "series.csv") == slurp(taken / "series.csv"));
      CHECK(json::parse(slurp(e.path() / "adaptive.json")).at("durations") ==
            json::parse(slurp(taken / "adaptive.json")).at("durations"));
      CHECK(json::parse(slurp(e.path() / "summary.json")).at("statistics") ==
            json::parse(slurp(taken / "summary.json")).at("statistics"));
    }
  }
}

TEST_CASE("reused runs: --reuse-from names a folder of results, for the local executor", "[study][cli][reuse][bad-input]") {
  const auto c = write_campaign("bad_reuse", {{"tight", adaptive(0.03, true)}});
  const fs::path out = scratch() / "bad_reuse_out";
  const auto missing = shell(study_run(c, "tight", out, "--reuse-from '" + (scratch() / "nowhere").string() + "'"));
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Contains("--reuse-from") && Contains("is not a folder"));
  const auto no_campaign = shell(study_run(c, "tight", out, "--reuse-from '" + scratch().string() + "'"));
  CHECK(no_campaign.exit_code == 2);
  CHECK_THAT(no_campaign.err, Contains("no campaign.json"));
  CHECK_FALSE(fs::exists(out));
  const auto slurm = shell("'" CFDDEM_STUDY_BIN "' run '" + c.string() + "' --profile tight --out '" + out.string() +
                           "' --executor slurm --reuse-from '" + scratch().string() + "'");
  CHECK(slurm.exit_code == 2);
  CHECK_THAT(slurm.err, Contains("--reuse-from") && Contains("--executor local"));
}
