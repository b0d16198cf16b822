#pragma once
// Every run of a campaign profile in one table (any study kind), with failed and pending
// runs listed so nothing is silently left out.
#include "reports/findings/campaign_findings.hpp"

namespace cfddem::findings {

document::Table runs_table(const CampaignContext& context);

// "done 6, failed 0, pending 0" and the failed runs' diagnoses.
std::string run_states(const results::ProfileResults& profile);

// A short description of a run: "pcm (clamp 0.35), cell_gradient, semi_implicit, quick".
std::string run_variant(const results::RunMetrics& run);

}  // namespace cfddem::findings
