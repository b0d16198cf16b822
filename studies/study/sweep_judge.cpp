#include "studies/study/sweep_judge.hpp"

#include "reports/criteria/sweep_verdicts.hpp"
#include "reports/results/campaign_results.hpp"

namespace cfddem::study {

campaign::SweepJudge sweep_judge(const std::filesystem::path& out, const std::string& profile, const std::string& study) {
  return [=] {
    const auto results = results::read_campaign_results(out);
    std::vector<results::RunMetrics> runs;
    for (const auto& p : results.profiles)
      if (p.name == profile) runs = results::finished_metrics(p);
    return analysis::critical_ratio(criteria::sweep_points(study, runs));
  };
}

}  // namespace cfddem::study
