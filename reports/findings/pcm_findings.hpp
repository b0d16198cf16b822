#pragma once
// Seed Fig. 4 (pcm_critical) and Fig. 5 (flow_regimes): PCM against the exact method on the
// same grids. chi = p_max,PCM / p_max,exact of the local pressure 45 mm up; psi_m,max the
// largest normalised net mass flow rate (seed Eq. 15) over the window.
#include "reports/criteria/pcm_verdict.hpp"
#include "reports/findings/campaign_findings.hpp"
#include "studies/analysis/equivalence.hpp"

namespace cfddem::findings {

// The PCM verdicts (reports/criteria/pcm_verdict.hpp) drawn and tabled.
using criteria::kChiTolerance;
using criteria::kPsiAcceptable;
using criteria::pcm_points;
using criteria::pcm_rule;
using criteria::PcmPoint;

CampaignFindings pcm_critical_findings(const CampaignContext& context);
CampaignFindings flow_regime_findings(const CampaignContext& context);

}  // namespace cfddem::findings
