#pragma once
// Seed Figs. 6-8 (domain_resolution, over S_d/S_c) and Figs. 9-10 (lower_limit, over S_c/d_p): does
// the pressure fluctuation 45 mm up reach its reference? Both are judged against a grid of their own
// sweep: domain resolution against its finest grid, the lower limit against its coarsest (the finest
// grids are the ones in question there, the coarsest averages over the most particles). The seed
// judged the lower limit against the experiment by eye; the experiment's 3 s trace knows its own
// dominant frequency to about +-0.8 Hz at 95 % (three 1 s segments), wider than the 25 % tolerance,
// so against it no grid could pass on frequency: it is shown beside the verdicts as a check of the
// reference, not as the judge (README.md's table of criteria; reports/generated/campaigns_adaptive/
// README.md has the decision). One rule for the report and for a sweep that refines itself.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "reports/results/experiment.hpp"
#include "reports/results/run_metrics.hpp"
#include "studies/analysis/equivalence.hpp"

namespace cfddem::criteria {

// A run matches its reference when its pressure SD is within kSdTolerance (relative) and
// its dominant frequency, where the window resolves one, within kFrequencyTolerance
// (relative) or one spectral bin, whichever is larger.
inline constexpr double kSdTolerance = 0.25;
inline constexpr double kFrequencyTolerance = 0.25;

struct Reference {
  std::string name;
  double sd, frequency;
  // 95 %; NaN: taken as exact
  double sd_half_width = std::numeric_limits<double>::quiet_NaN();
  double frequency_half_width = std::numeric_limits<double>::quiet_NaN();
  const results::RunMetrics* run = nullptr;  // the reference run itself, if one
};

// The run of the largest S_d/S_c; `runs` must not be empty.
Reference finest_reference(const std::vector<const results::RunMetrics*>& runs);
// The run of the largest S_c/d_p; `runs` must not be empty.
Reference coarsest_reference(const std::vector<const results::RunMetrics*>& runs);
// The experiment's SD and frequency with their 95 % intervals (results::ExperimentalPressure).
Reference experiment_reference(const results::ExperimentalPressure& experiment);

// What a resolution sweep is judged against: domain resolution its finest grid, the lower limit its
// coarsest. `runs` must not be empty.
Reference judging_reference(bool by_domain, const std::vector<const results::RunMetrics*>& runs);

// Why a sweep cannot be judged yet: the grid its plan judges by (the largest planned S_d/S_c for
// domain resolution, the largest planned S_c/d_p for the lower limit, from the grid axis's
// parameters) has not finished, so the finished runs' own finest or coarsest would stand in for it.
// None when it has finished, or when the plan names no grid ratios.
std::optional<std::string> reference_not_finished(const results::ProfileResults& profile, bool by_domain);

// Equivalence tests on the 95 % intervals (studies/analysis/equivalence.hpp): the SD ratio against
// 1 +- kSdTolerance, the frequency difference against kFrequencyTolerance or one spectral bin.
analysis::Verdict matches(const results::RunMetrics& run, const Reference& reference);

std::string resolution_rule(const Reference& reference);

}  // namespace cfddem::criteria
