#pragma once
// What a campaign's results show, as report sections, and the critical ratios it measured:
// one reader per study kind (studies/campaign/campaign_spec.hpp kStudyKinds).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "reports/document/report.hpp"
#include "reports/results/campaign_results.hpp"
#include "reports/results/experiment.hpp"
#include "reports/results/run_metrics.hpp"
#include "studies/analysis/critical_ratio.hpp"
#include "studies/refmap/criteria.hpp"

namespace cfddem::findings {

enum class Criterion { pcm, domain_resolution, lower };

struct CriticalFinding {
  Criterion criterion;
  std::string label;     // e.g. "(S_c/d_p)_PCM at 0.9 m/s"
  analysis::CriticalRatio measured;
  std::string rule;      // how a run was judged acceptable
  std::string campaign, profile;
};

struct CampaignContext {
  const results::CampaignResults& campaign;
  const results::ProfileResults& profile;
  std::vector<results::RunMetrics> runs;  // finished runs, plan order
  std::filesystem::path figure_folder;     // PNGs go here
  const results::ExperimentalPressure* experiment;  // null when the data is missing
  // Names this profile's figures apart from another campaign folder's profile of the same campaign
  // and profile names (campaign 3's 10 s and 30 s results, say); empty: none shares them.
  std::string folder_tag = {};
  // <figure_folder>/<campaign>_<profile>[_<folder_tag>]_<what>.png
  std::string figure_name(const std::string& what) const;
  // The campaign's name, with "in <folder_tag>" where another folder's campaign shares it.
  std::string campaign_label() const;
  const results::RunResult& run_of(const results::RunMetrics& metrics) const;  // the finished run behind them
};

struct CampaignFindings {
  std::vector<document::Section> sections;
  std::vector<CriticalFinding> critical;
};

CampaignFindings campaign_findings(const CampaignContext& context);

// The seed's value of a criterion (3.82 +- 0.02, 19.3 +- 0.92, 1.63 +- 0.07).
refmap::Criterion seed_value(Criterion criterion);
std::string criterion_name(Criterion criterion);

// Measured criteria where a campaign found them (the first that did), the seed's elsewhere:
// {"thresholds": what `cfddem-advise --thresholds` reads, "sources": where each came from}.
nlohmann::json measured_thresholds(const std::vector<CriticalFinding>& found);

}  // namespace cfddem::findings
