#pragma once
// Seed Figs. 6-8 (domain_resolution, over S_d/S_c) and Figs. 9-10 (lower_limit, over
// S_c/d_p): does the pressure fluctuation 45 mm up reach its reference? Domain resolution
// is judged against the finest grid of the sweep, the lower limit against the experiment
// (the finest grids are the ones in question there); the other reference is shown too.
#include "reports/criteria/resolution_verdict.hpp"
#include "reports/findings/campaign_findings.hpp"

namespace cfddem::findings {

// The verdicts (reports/criteria/resolution_verdict.hpp) drawn and tabled.
using criteria::kFrequencyTolerance;
using criteria::kSdTolerance;

CampaignFindings domain_resolution_findings(const CampaignContext& context);
CampaignFindings lower_limit_findings(const CampaignContext& context);

}  // namespace cfddem::findings
