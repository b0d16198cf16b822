#pragma once
// A profile's runs under way (results::UnderWayRun): what each had reached when its results were
// kept, beside the finished runs but in none of their verdicts.
#include <optional>

#include "reports/findings/campaign_findings.hpp"

namespace cfddem::findings {

// None when the profile has no run under way. A run whose files cannot be read gets a row saying so.
std::optional<document::Table> under_way_table(const CampaignContext& context);

}  // namespace cfddem::findings
