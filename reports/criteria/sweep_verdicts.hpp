#pragma once
// The verdicts of a campaign's sweep as cfddem-report gives them, for the study kinds whose criterion
// is one critical ratio of one sweep: pcm_critical (S_c/d_p, PCM against exact), domain_resolution
// (S_d/S_c, against the finest grid) and lower_limit (S_c/d_p, against the coarsest grid;
// resolution_verdict.hpp says why not the experiment). cfddem-study refines such a sweep by them.
#include <string>
#include <vector>

#include "reports/results/run_metrics.hpp"
#include "studies/analysis/critical_ratio.hpp"

namespace cfddem::criteria {

// One point per grid at the study's ratio. Throws std::invalid_argument for another study kind.
std::vector<analysis::SweepPoint> sweep_points(const std::string& study, const std::vector<results::RunMetrics>& runs);

}  // namespace cfddem::criteria
