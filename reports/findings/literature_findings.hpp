#pragma once
// The literature map (seed Fig. 12) with the grids the campaigns ran drawn on the reference
// bed's domain curve, and the map redrawn with the measured criteria.
#include <filesystem>
#include <vector>

#include "reports/document/report.hpp"
#include "reports/results/run_metrics.hpp"
#include "studies/refmap/criteria.hpp"

namespace cfddem::findings {

document::Section literature_section(const std::vector<results::RunMetrics>& runs, const refmap::Thresholds& measured,
                                     const std::filesystem::path& figure_folder);

}  // namespace cfddem::findings
