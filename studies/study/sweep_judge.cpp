#include "studies/study/sweep_judge.hpp"

#include <optional>

#include "reports/criteria/sweep_verdicts.hpp"
#include "reports/results/campaign_results.hpp"
#include "solver/core/input_error.hpp"

namespace cfddem::study {

campaign::SweepJudge sweep_judge(const std::filesystem::path& out, const std::string& profile, const std::string& study) {
  return [=] {
    const auto results = results::read_campaign_results(out);
    std::vector<results::RunMetrics> runs;
    for (const auto& p : results.profiles)
      if (p.name == profile) runs = results::finished_metrics(p);
    // The lower limit is judged against the experiment where its data is at hand, as the report does.
    std::optional<results::ExperimentalPressure> experiment;
    try {
      experiment = results::read_experimental_pressure();
    } catch (const core::InputError&) {
    }
    return analysis::critical_ratio(criteria::sweep_points(study, runs, experiment ? &*experiment : nullptr));
  };
}

}  // namespace cfddem::study
