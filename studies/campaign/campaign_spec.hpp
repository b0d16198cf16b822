#pragma once
// A campaign: a base scene plus sweep axes, expanded into runs (README "cfddem-study").
//   {"name": "pcm_vs_exact", "base_scene": "reference_bed.json",
//    "axes": [{"name": "ratio", "cell_to_particle": [1.29, 2.38, 3.82]},
//             {"name": "method", "path": "/void_fraction/method", "values": ["pcm", "exact"]}],
//    "profiles": {"quick": {"duration": 1.0, "statistics": [0.5, 1.0],
//                           "axes": {"ratio": [2.38, 3.82]}, "scene": {"/output/vtk_every": 0}},
//                 "full":  {"duration": 10.0, "statistics": [5.0, 10.0]}}}
// A profile may sweep fewer points of an axis (`axes`: name -> values) and set scene values
// (`scene`: JSON pointer -> value, the pointer must exist in the base scene). An adaptive profile adds
//   "until": {"pressure_z45mm.sd": 0.075, ...}, "max_duration": 10.0, "step": 1.0
// (studies/analysis/precision_targets.hpp); its statistics window must end at its duration, as the
// window then grows with the run. A profile of a pcm_critical, domain_resolution or lower_limit
// campaign may refine its sweep: "refine": {"axis": "ratio", "half_width": 0.1, "max_added": 4}
// (sweep_refinement.hpp).
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/campaign/adaptive_run.hpp"

namespace cfddem::campaign {

enum class AxisKind {
  scene_path,        // any value at a JSON pointer of the scene
  cell_to_particle,  // target S_c/d_p: picks the grid
  domain_to_cell,    // target S_d/S_c: picks the grid
  scene_patch,       // several scene values at once: each value a JSON merge patch (RFC 7386)
};

struct Axis {
  std::string name;
  AxisKind kind;
  std::string path;                     // JSON pointer, for scene_path
  std::vector<nlohmann::json> values;   // at least one
};

// An adaptive sweep (sweep_refinement.hpp): grid points added to `axis` until the critical ratio's
// uncertainty is at most half_width (in the axis's ratio) or max_added points were added.
struct RefineSettings {
  std::string axis;
  double half_width = 0;
  std::size_t max_added = 4;
};

struct Profile {
  double duration;          // simulated seconds
  double statistics_begin;  // statistics window [begin, end], s
  double statistics_end;
  std::map<std::string, std::vector<nlohmann::json>> axis_values;  // replaces the axis's values
  nlohmann::json scene = nlohmann::json::object();                 // JSON pointer -> value
  // An adaptive profile ("until", "max_duration", "step"): each run goes on past `duration` until its
  // precision targets are met (adaptive_run.hpp). Shared with the runs' tasks.
  std::shared_ptr<const AdaptiveSettings> adaptive;
  // Not part of a run's identity: refining adds runs, it changes none.
  std::optional<RefineSettings> refine;
};

struct CampaignSpec {
  std::string name;
  std::string description;           // optional: what the campaign reproduces (shown by reports)
  std::string study = "generic";     // how cfddem-report reads it: one of kStudyKinds
  std::filesystem::path source;      // the campaign file
  nlohmann::json base_scene;         // as read, with a relative bed_file made absolute
  std::filesystem::path base_scene_path;
  std::vector<Axis> axes;
  std::map<std::string, Profile> profiles;
};

// The analyses cfddem-report knows (README "cfddem-report").
inline const std::vector<std::string> kStudyKinds{"generic",     "pcm_critical", "flow_regimes", "domain_resolution",
                                                  "lower_limit", "convection",   "term_audit",   "speed_error",
                                                  "published_profiles"};

// The study kinds whose criterion is one critical ratio of one sweep, which a profile may refine
// (judged by reports/criteria/sweep_verdicts.hpp), and the axis kind each sweeps.
inline const std::map<std::string, AxisKind> kRefinableStudies{{"pcm_critical", AxisKind::cell_to_particle},
                                                               {"domain_resolution", AxisKind::domain_to_cell},
                                                               {"lower_limit", AxisKind::cell_to_particle}};

// Throws core::InputError naming the key path (campaign.axes[1].values, ...).
CampaignSpec parse_campaign(const nlohmann::json& campaign, const std::filesystem::path& source);
CampaignSpec read_campaign_file(const std::filesystem::path& path);

}  // namespace cfddem::campaign
