#pragma once
// An adaptive profile's runs (studies/campaign/adaptive_run.hpp): how far each ran, the precision
// its targets reached and why it stopped, and what the profile cost against every run going to
// its maximum duration.
#include <optional>
#include <string>

#include "reports/findings/campaign_findings.hpp"

namespace cfddem::findings {

// None when no finished run of the profile has adaptive.json.
std::optional<document::Table> adaptive_table(const CampaignContext& context);

// "8 adaptive runs simulated 23 s in all, 29 % of the 80 s of every run at its maximum duration; 3.1 h
// of wall time summed over the runs": empty when no run is adaptive.
std::string adaptive_cost(const CampaignContext& context);

// A refining sweep's rounds (refinement.json): runs judged, the bracket, the undecided points, the grid
// target added; none when the profile does not refine. `stopped` gets why it stopped.
std::optional<document::Table> refinement_table(const CampaignContext& context, std::string& stopped);

}  // namespace cfddem::findings
