#pragma once
// An adaptive profile's run (README "Campaigns"): it runs to the profile's duration, then goes on in
// steps of simulated time from its own state (`cfddem extend`) until every precision target of the
// profile's "until" is met or its max_duration is reached, and records the intervals it reached and
// why it stopped (adaptive.json in the run's folder).
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/core/json_object.hpp"

#include "studies/analysis/precision_targets.hpp"

namespace cfddem::campaign {

struct AdaptiveSettings {
  nlohmann::json until;  // as the profile wrote it
  std::vector<analysis::PrecisionTarget> targets;
  double max_duration = 0;  // s
  double step = 0;          // s of simulated time per extension
  // "stop_when_above": {"psi_m": 0.01}: a column whose maximum over the window already exceeds its
  // value decides the run (a maximum only grows with its window), which then stops early and says so.
  std::map<std::string, double> stop_when_above;
  // "stop_when_below": {"pressure_z45mm.sd": 1.0}: a target of "until" whose 95 % interval lies wholly
  // below its value decides the run: a fluctuation known to be that small fails any resolution
  // criterion judged against a bubbling bed (a bed that does not fluidise on its grid), where its
  // relative precision could never be met.
  std::map<std::string, double> stop_when_below;
};

// How AdaptiveResult::stopped begins for each way a finished run ends (run_reuse.cpp reads them back).
inline constexpr const char* kStoppedTargetsMet = "every precision target met";
inline constexpr const char* kStoppedDecided = "decided early";
inline constexpr const char* kStoppedAtMaximum = "maximum duration";

struct AdaptiveResult {
  std::vector<double> durations;  // the run's end after its first segment and after each extension
  std::vector<analysis::TargetReading> readings;  // at the last
  std::string stopped;  // why it stopped: targets met, maximum duration, an extension that failed
  bool ok = false;      // a finished run at the last duration
};

// `dir` holds a finished run that kept its state (summary.json, series.csv, state.bin) or one whose
// extension was killed (no summary.json: it is first extended to the duration its scene names).
// `extend(t)` continues the run in `dir` to t s and returns the solver's exit code. `first_duration`
// is the end of the run's first segment (its staged scene's duration): an attempt that goes on from
// a later end lists the ends the killed attempts passed, one step apart, before its own.
// While it goes on it keeps kAdaptiveProgressFile in `dir`: the readings at the last end and the
// window they were read over, which `cfddem-study status` shows; it is removed as the run stops.
AdaptiveResult continue_until_precise(const std::filesystem::path& dir, const AdaptiveSettings& settings,
                                      double first_duration, const std::function<int(double)>& extend);

inline constexpr const char* kAdaptiveProgressFile = "adaptive_progress.json";

nlohmann::json to_json(const AdaptiveResult& result, const AdaptiveSettings& settings);

// The settings as a staged task keeps them for a run away from this process (a SLURM node's
// `cfddem-study run-task`): {"until", "max_duration", "step", "stop_when_above"} and "stop_when_below"
// where the profile has it.
inline constexpr const char* kAdaptiveSettingsFile = "adaptive_settings.json";
nlohmann::json settings_json(const AdaptiveSettings& settings);
// Throws core::InputError naming `field` and the key.
AdaptiveSettings settings_from_json(const nlohmann::json& settings, const std::string& field);

// Reads the optional "stop_when_above" (an object of COLUMN: finite number) and "stop_when_below"
// (TARGET: positive finite number, each a target of s.targets, so read "until" first) of `o` into
// `s`, for a campaign's profile and a staged task's settings alike. An empty object is refused
// unless `allow_empty` (settings_json writes stop_when_above even when it holds nothing). Throws
// core::InputError naming the key.
void read_stop_limits(core::JsonObject& o, AdaptiveSettings& s, bool allow_empty);

}  // namespace cfddem::campaign
