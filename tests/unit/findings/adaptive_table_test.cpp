// The report's account of an adaptive profile: each run's durations, stop and intervals, and its
// cost against every run at its maximum duration.
#include <catch2/catch.hpp>

#include <algorithm>

#include "reports/findings/adaptive_table.hpp"
#include "reports/findings/figure_data.hpp"
#include "reports/findings/runs_table.hpp"

using namespace cfddem;
using nlohmann::json;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {
results::RunResult adaptive_run(const std::string& id, std::vector<double> durations, bool met, double wall) {
  results::RunResult r;
  r.id = id;
  r.state = "done";
  r.wall_seconds = wall;
  json target{{"target", "pressure_z45mm.sd"}, {"accepted_relative_half_width", 0.1}, {"met", met},
              {"value", 80.0}, {"half_width", met ? 6.0 : 12.0}, {"relative_half_width", met ? 0.075 : 0.15}};
  r.adaptive = {{"durations", durations}, {"max_duration", 10.0}, {"step", 1.0}, {"targets", {target}},
                {"stopped", met ? "every precision target met" : "maximum duration 10 s reached with targets unmet"}};
  return r;
}
results::RunMetrics metrics(const std::string& id, double simulated = 0) {
  results::RunMetrics m;
  m.id = id;
  m.simulated_seconds = simulated;
  return m;
}
}  // namespace

TEST_CASE("the adaptive table shows each run's stop, intervals and the profile's cost", "[findings][adaptive]") {
  results::CampaignResults campaign;
  campaign.name = "pcm_vs_exact";
  results::ProfileResults profile;
  profile.name = "adaptive";
  profile.runs = {adaptive_run("a", {2, 3, 4}, true, 3600), adaptive_run("b", {2, 3, 4, 5, 6, 7, 8, 9, 10}, false, 7200)};
  const findings::CampaignContext c{campaign, profile, {metrics("a"), metrics("b")}, {}, nullptr};
  const auto table = findings::adaptive_table(c);
  REQUIRE(table);
  REQUIRE(table->rows.size() == 2);
  CHECK(table->rows[0][1] == "2, 3, 4 s");
  CHECK(table->rows[0][2] == "every precision target met");
  CHECK(table->rows[0][3] == "pressure_z45mm.sd 80 +- 6 (7.5 % <= 10 %)");
  CHECK(table->rows[1][3] == "pressure_z45mm.sd 80 +- 12 (15 % > 10 %)");
  // 4 + 10 = 14 s of the 20 s both runs at 10 s would have taken; 3 h of wall time.
  CHECK_THAT(findings::adaptive_cost(c), Contains("2 adaptive runs simulated 14 s in all, 70 % of the 20 s") &&
                                             Contains("3 h of wall time"));
  // A fixed-duration profile has neither.
  profile.runs[0].adaptive = profile.runs[1].adaptive = json();
  CHECK_FALSE(findings::adaptive_table(c));
  CHECK(findings::adaptive_cost(c).empty());
}

TEST_CASE("a refining sweep's rounds are tabled with why it stopped", "[findings][adaptive][refine]") {
  results::CampaignResults campaign;
  results::ProfileResults profile;
  profile.name = "adaptive";
  const findings::CampaignContext none{campaign, profile, {}, {}, nullptr};
  std::string stopped;
  CHECK_FALSE(findings::refinement_table(none, stopped));
  profile.refinement = json::parse(R"({"axis": "ratio", "half_width": 0.1, "max_added": 3, "added": [3.05],
    "rounds": [{"runs": 8, "found": true, "bracket": [2.38, 3.82], "undecided": [3.3], "added": 3.05},
               {"runs": 10, "found": true, "bracket": [3.05, 3.3], "undecided": [], "added": null}],
    "stopped": "no realisable grid lies between 3.05 and 3.3 that the sweep lacks"})");
  const findings::CampaignContext c{campaign, profile, {}, {}, nullptr};
  const auto table = findings::refinement_table(c, stopped);
  REQUIRE(table);
  REQUIRE(table->rows.size() == 2);
  CHECK(table->rows[0] == std::vector<std::string>{"1", "8", "2.38 - 3.82", "3.3", "3.05"});
  CHECK(table->rows[1] == std::vector<std::string>{"2", "10", "3.05 - 3.3", "-", "-"});
  CHECK(stopped == "no realisable grid lies between 3.05 and 3.3 that the sweep lacks");
  CHECK_THAT(table->caption, Contains("+- 0.1") && Contains("no realisable grid"));
}

TEST_CASE("the runs table says each adaptive run has its own window, a fixed profile's is the profile's",
          "[findings][adaptive]") {
  results::CampaignResults campaign;
  results::ProfileResults profile;
  profile.name = "adaptive";
  profile.duration = 4;  // from the first finished run: not the others'
  profile.statistics_window = {1, 4};
  profile.runs = {adaptive_run("a", {2, 3, 4}, true, 3600), adaptive_run("b", {2, 3, 4, 5, 6, 7, 8, 9, 10}, false, 7200)};
  const findings::CampaignContext c{campaign, profile, {metrics("a", 4), metrics("b", 10)}, {}, nullptr};
  CHECK_THAT(findings::runs_table(c).caption,
             StartsWith("All finished runs of profile adaptive (statistics from 1 s to each run's end, 4-10 s simulated);"));
  profile.runs[0].adaptive = profile.runs[1].adaptive = json();
  CHECK_THAT(findings::runs_table(c).caption, StartsWith("All finished runs of profile adaptive (statistics over 1-4 s of 4 s);"));
  const findings::CampaignContext none{campaign, profile, {}, {}, nullptr};
  CHECK_THAT(findings::runs_table(none).caption, Contains("(no run has finished yet)"));
}

TEST_CASE("the runs table's frequency is the segments' mean the verdicts judge, not the Welch peak", "[findings]") {
  results::CampaignResults campaign;
  results::ProfileResults profile;
  profile.name = "fixed";
  profile.runs = {adaptive_run("a", {4}, true, 3600)};
  profile.runs[0].adaptive = json();
  results::RunMetrics r = metrics("a", 4);
  r.pressure_frequency.value = 2.99;  // the whole window's Welch peak
  r.pressure_frequency_estimate = 3.34;
  r.pressure_frequency_half_width = 0.46;
  const findings::CampaignContext c{campaign, profile, {r}, {}, nullptr};
  const auto table = findings::runs_table(c);
  const auto column = std::find(table.header.begin(), table.header.end(), "f p 45 mm [Hz]") - table.header.begin();
  REQUIRE(table.rows.size() == 1);
  CHECK(table.rows[0][static_cast<std::size_t>(column)] == findings::number(3.34));
}
