#pragma once
// Runs a campaign's pending runs through an executor into its result store, and reports
// where a campaign stands.
#include <filesystem>
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "studies/campaign/campaign_spec.hpp"
#include "studies/campaign/executor.hpp"

namespace cfddem::campaign {

struct CampaignTally {
  std::size_t planned = 0;
  std::size_t skipped = 0;  // already done before this call
  std::size_t done = 0;     // finished now
  std::size_t failed = 0;   // failed now
};

// Plans `profile`, claims and locks `out`, writes `<profile>/plan.json`, then executes every
// run that is not done yet (failed ones are retried). Progress lines go to `progress`.
CampaignTally run_campaign(const CampaignSpec& campaign, const std::filesystem::path& out, const std::string& profile,
                           Executor& executor, std::ostream& progress);

// Per-run state of every profile planned in `out`: {"campaign", "profiles": {name: {...}}}.
nlohmann::json campaign_status(const std::filesystem::path& out);

}  // namespace cfddem::campaign
