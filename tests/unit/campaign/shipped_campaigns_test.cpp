// Every shipped campaign plans in every profile, and the quick profiles' run ids are those of the
// committed quick results (reports/generated/campaigns_quick/results/): a change to how runs are
// identified (an adaptive profile's settings, a grid rule) must not orphan results already run.
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>

#include "solver/core/json_object.hpp"
#include "studies/campaign/campaign_spec.hpp"
#include "studies/campaign/run_plan.hpp"

namespace fs = std::filesystem;
using namespace cfddem::campaign;

namespace {
const fs::path kRoot = CFDDEM_SOURCE_DIR;
const char* const kCampaigns[] = {"01_pcm_vs_exact", "02_flow_regimes", "03_domain_resolution", "04_lower_limit",
                                  "05_convection",   "06_term_audit",   "07_speed_error",  "08_spouted_bed"};
}  // namespace

TEST_CASE("every shipped campaign plans in every profile", "[campaign][shipped]") {
  for (const char* name : kCampaigns) {
    const auto spec = read_campaign_file(kRoot / "studies" / "campaigns" / (std::string(name) + ".json"));
    CHECK(spec.profiles.count("quick") == 1);
    CHECK(spec.profiles.count("full") == 1);
    for (const auto& [profile, p] : spec.profiles) {
      INFO(name << " " << profile);
      const auto plan = plan_runs(spec, profile);
      CHECK_FALSE(plan.empty());
      if (p.adaptive) CHECK(p.adaptive->max_duration >= p.duration);
    }
  }
  CHECK(read_campaign_file(kRoot / "studies" / "campaigns" / "01_pcm_vs_exact.json").profiles.at("adaptive").adaptive);
}

TEST_CASE("the quick profiles' run ids are those of the committed quick results", "[campaign][shipped]") {
  const fs::path results = kRoot / "reports" / "generated" / "campaigns_quick" / "results";
  // Campaigns 2, 5 and 7 were last run (9cd034b) before a profile's settings joined a run's identity,
  // so their committed ids are of that older scheme; the others were rerun since.
  for (const char* name : {"01_pcm_vs_exact", "03_domain_resolution", "04_lower_limit", "06_term_audit"}) {
    INFO(name);
    const fs::path plan_file = results / name / "quick" / "plan.json";
    REQUIRE(fs::exists(plan_file));
    std::set<std::string> committed, planned;
    const auto plan = cfddem::core::read_json_file(plan_file, "plan.json");
    for (const auto& r : plan.at("runs")) committed.insert(r.at("id").get<std::string>());
    const auto spec = read_campaign_file(kRoot / "studies" / "campaigns" / (std::string(name) + ".json"));
    for (const auto& r : plan_runs(spec, "quick")) planned.insert(r.id);
    CHECK(planned == committed);
  }
}
