#pragma once
// A campaign expanded for one profile: the product of its axes, each run with a stable id
// derived from its parameters and a fully resolved scene.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/campaign/campaign_spec.hpp"

namespace cfddem::campaign {

struct PlannedRun {
  std::string id;             // e.g. "ratio-2.38_method-pcm-3f2a9c1e": readable, and unique by its hash
  nlohmann::json parameters;  // axis name -> value (grid axes: target, realised ratios and cells)
  nlohmann::json scene;       // the base scene with every axis and the profile applied
};

// A check of a whole plan before anything is written (solver_precheck.hpp); throws core::InputError.
using PlanCheck = std::function<void(const std::vector<PlannedRun>&)>;

// Relative mismatch allowed between a grid target and the nearest structured grid.
inline constexpr double kGridTargetTolerance = 0.10;

// Throws core::InputError for an unknown profile, a sweep path missing from the base scene,
// or a grid target no grid meets within kGridTargetTolerance.
std::vector<PlannedRun> plan_runs(const CampaignSpec& campaign, const std::string& profile);

// FNV-1a 64 of the canonical JSON text: stable across runs, machines and compilers.
std::string stable_hash(const nlohmann::json& value);

}  // namespace cfddem::campaign
