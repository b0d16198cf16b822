#pragma once
// Before a pcm_critical campaign runs, the a-priori PCM check (studies/pcmcheck) on the packed bed
// its scenes start from, over the grids of its PCM runs: an estimate of the critical S_c/d_p in a
// second, which the campaign then measures dynamically and cfddem-report sets beside it.
#include <optional>

#include <nlohmann/json.hpp>

#include "studies/campaign/campaign_spec.hpp"
#include "studies/campaign/run_plan.hpp"

namespace cfddem::study {

// File name in DIR/<profile>/, beside plan.json.
inline constexpr const char* kAprioriFile = "packed_bed_check.json";

// `cfddem-advise packed-bed --json`'s answer for the plan's PCM runs (void_fraction.method "pcm"),
// on the grids and domain of their scenes and the bed file of the first; none when the campaign is
// not pcm_critical, has no PCM run or its scenes start from no bed file.
std::optional<nlohmann::json> apriori_pcm_check(const campaign::CampaignSpec& spec,
                                                const std::vector<campaign::PlannedRun>& plan);

}  // namespace cfddem::study
