#pragma once
// The judge of a refining sweep (studies/campaign/sweep_refinement.hpp): the critical ratio of a
// profile's finished runs, from their result files, by the verdicts cfddem-report gives
// (reports/criteria/sweep_verdicts.hpp), so that a sweep stops where its report would bracket it.
#include <filesystem>
#include <string>

#include "studies/campaign/campaign_runner.hpp"

namespace cfddem::study {

campaign::SweepJudge sweep_judge(const std::filesystem::path& out, const std::string& profile, const std::string& study);

}  // namespace cfddem::study
