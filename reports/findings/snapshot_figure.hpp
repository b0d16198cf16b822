#pragma once
// Seed Figs. 6 and 9 analog: the bed seen from the front (x against z), one row per run,
// one panel per snapshot time across the statistics window.
#include <optional>
#include <string>
#include <vector>

#include "reports/findings/campaign_findings.hpp"

namespace cfddem::findings {

inline constexpr std::size_t kSnapshotColumns = 6;

struct SnapshotRow {
  std::string label;  // e.g. "S_d/S_c 19.2"
  const results::RunResult* run;
};

// The figure file, or nothing when no run of `rows` wrote particle snapshots in the window.
std::optional<std::filesystem::path> snapshot_figure(const CampaignContext& context, const std::vector<SnapshotRow>& rows);

}  // namespace cfddem::findings
