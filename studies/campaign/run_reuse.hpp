#pragma once
// A finished run of another campaign folder that a planned run would repeat exactly, found so that
// the campaign copies it instead of computing it again (`cfddem-study run --reuse-from DIR`).
//
// "Exactly": the same scene (grid, physics, duration, statistics window and output, compared as
// JSON) and, for an adaptive profile, the same rules (until, step, stop_when_above, stop_when_below) and a stop this
// profile would have made too: its targets met, or decided early, at or before this profile's
// max_duration, or the same max_duration reached. A run's results follow from its scene bit for bit
// on any thread count (README "Trustworthy numbers"), so the copy holds what this campaign would
// have computed with the donor's binary (its summary.json names the commit).
//
// A donor that ran to a lower maximum with its targets unmet is the start of the planned run: where
// it kept its final state (state.bin), the planned run continues from it, one step at a time as the
// donor would have gone on, instead of simulating the donor's seconds again.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/campaign/adaptive_run.hpp"
#include "studies/campaign/run_plan.hpp"

namespace cfddem::campaign {

struct ReusableRun {
  std::filesystem::path dir;  // <folder>/<profile>/runs/<id>
  std::string why;            // one sentence for run.json
  bool continues = false;     // the donor is this run's beginning, not the whole of it
};

// Searches `<folder>/*/runs/*/` of each folder, in the order given; the first match wins.
// `adaptive` is the planned run's profile settings, null for a fixed-duration profile.
std::optional<ReusableRun> find_reusable(const PlannedRun& run, const AdaptiveSettings* adaptive,
                                         const std::vector<std::filesystem::path>& folders);

// The campaign's own finished run `done_dir`, when today's rule would not have stopped it where it
// stopped (a frequency met on fewer segments than a stop needs now: a record of an older runner)
// and it kept its state to go on from; nothing otherwise.
std::optional<ReusableRun> stopped_short(const std::filesystem::path& done_dir, const PlannedRun& run,
                                         const AdaptiveSettings& adaptive);

// Moves the campaign's own finished run `own` (from stopped_short) to `staging`, whole (its VTK
// folder too), with kContinuedFromFile, so that the executor goes on from its end; `staging` must
// not exist.
void reopen(const ReusableRun& own, const std::filesystem::path& staging);

// Copies the donor's files into `staging` (every plain file but checkpoints and states; not its VTK
// folder) and returns its run.json with this run's id and a "reused_from" entry.
nlohmann::json copy_reusable(const ReusableRun& donor, const std::string& id, const std::filesystem::path& staging);

// The file in a staging folder that says which donor a continued run began as; land_run moves it
// into run.json as "continued_from".
inline constexpr const char* kContinuedFromFile = "continued_from.json";

// Stages a continuing donor: its files and final state (not its checkpoint, VTK folder, run.json or
// adaptive.json) and kContinuedFromFile, so that the executor resumes the run from the donor's end.
void stage_continuation(const ReusableRun& donor, const std::filesystem::path& staging);

}  // namespace cfddem::campaign
