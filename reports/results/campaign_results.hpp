#pragma once
// A campaign's results folder as cfddem-study leaves it (studies/campaign/result_store.hpp):
// campaign.json, <profile>/plan.json, <profile>/runs/<id>/, <profile>/failed/<id>/ and, for a
// pcm_critical campaign, <profile>/packed_bed_check.json; and <profile>/in_progress/<id>/ where kept.
// Read only; nothing here runs or changes a run.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cfddem::results {

struct RunResult {
  std::string id;
  std::string state;            // done, failed or pending
  nlohmann::json parameters;    // axis name -> value, as planned
  nlohmann::json scene;         // resolved_scene.json (done runs)
  nlohmann::json summary;       // summary.json (done runs)
  std::filesystem::path folder;  // empty for pending runs
  std::string diagnosis;        // failed runs
  double wall_seconds = 0;      // run.json
  nlohmann::json adaptive;      // adaptive.json of an adaptive profile's run (null otherwise)
};

// A planned run still going on when its results were kept (<profile>/in_progress/<id>/, written by
// reports/generated/campaigns_adaptive/keep_results.py --in-progress): its series.csv up to
// `series_until`, the end at which its targets were last read. It stays pending: no verdict reads it.
struct UnderWayRun {
  std::string id;
  nlohmann::json parameters;     // axis name -> value, as planned
  nlohmann::json scene;          // resolved_scene.json: the segment it was running, not this end
  std::filesystem::path folder;
  double series_until = 0;       // s
};

struct ProfileResults {
  std::string name;
  std::vector<RunResult> runs;  // in plan order
  std::vector<UnderWayRun> under_way;  // pending runs with kept seconds, in plan order
  double duration = 0;          // simulated s, from the first finished run (0 when none)
  std::array<double, 2> statistics_window{0, 0};
  // packed_bed_check.json: the a-priori PCM check cfddem-study ran on a pcm_critical campaign's
  // grids before its runs (null when absent).
  nlohmann::json apriori_check;
  // refinement.json of a profile that refines its sweep (studies/campaign/sweep_refinement.hpp): its
  // rounds and why it stopped (null when absent).
  nlohmann::json refinement;
  std::size_t count(const std::string& state) const;
};

struct CampaignResults {
  std::string name;
  std::string description;
  std::string study;  // generic, pcm_critical, ... (studies/campaign/campaign_spec.hpp)
  std::filesystem::path folder;
  std::vector<ProfileResults> profiles;  // profiles with a plan.json, by name
};

// The grid a sweep's grid axis planned for a run (studies/campaign/grid_target.hpp): its cells and its
// S_c/d_p and S_d/S_c by the sweep's one measure; none for a run of no grid axis (grids by scene patches).
struct PlannedGrid {
  std::array<int, 3> cells{0, 0, 0};
  double cell_to_particle = 0, domain_to_cell = 0;
};
std::optional<PlannedGrid> planned_grid(const nlohmann::json& parameters);

// `dir` is one campaign's folder (it holds campaign.json) or a folder of such folders.
// Throws core::InputError("DIR", ...) when it holds no campaign.
std::vector<CampaignResults> read_results(const std::filesystem::path& dir);

CampaignResults read_campaign_results(const std::filesystem::path& campaign_dir);

}  // namespace cfddem::results
