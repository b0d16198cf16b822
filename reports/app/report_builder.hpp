#pragma once
// Builds the validation report of one or more campaign result folders: every campaign's
// findings, the measured critical ratios against the seed's, the literature map.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/document/report.hpp"
#include "reports/findings/campaign_findings.hpp"

namespace cfddem::report_app {

struct BuiltReport {
  document::Report report;
  std::vector<findings::CriticalFinding> critical;
  nlohmann::json thresholds;  // findings::measured_thresholds
  nlohmann::json summary;     // what --json prints
};

// `profile`: only that profile of each campaign (all when empty). Figures go to `figure_folder`.
BuiltReport build_report(const std::filesystem::path& results_dir, const std::string& profile,
                         const std::filesystem::path& figure_folder);

}  // namespace cfddem::report_app
