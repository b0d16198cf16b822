#pragma once
// Where a campaign's results live, and what state each run is in. Layout of DIR:
//   campaign.json                       which campaign this is (refuses another's DIR)
//   <profile>/runs/<id>/                a finished run: scene.json, the solver's files, run.json
//   <profile>/failed/<id>/              a failed run: its log and run.json with the diagnosis
//   <profile>/staging/<id>.<pid>/       a run in progress
// A run is moved from staging to runs/ or failed/ by one rename, so a run killed at any
// moment (kill -9 included) leaves a complete result or none; stale staging is swept.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/campaign/campaign_spec.hpp"
#include "studies/campaign/run_plan.hpp"

namespace cfddem::campaign {

enum class RunState { pending, done, failed };

struct RunRecord {
  std::string id;
  RunState state;
  nlohmann::json run;  // run.json when done or failed
};

class ResultStore {
 public:
  ResultStore(std::filesystem::path root, std::string profile);

  const std::filesystem::path& root() const noexcept { return root_; }
  std::filesystem::path done_dir(const std::string& id) const;
  std::filesystem::path failed_dir(const std::string& id) const;
  // The staging folder of a run: the one a killed attempt left with a checkpoint.bin or an adaptive
  // segment's state.bin (the run then continues from it), else a new one.
  std::filesystem::path staging_dir(const std::string& id) const;
  // The staging folder of a run that is (or was, until killed) in progress: of several, the one
  // written last; nothing when the run has none.
  std::optional<std::filesystem::path> in_progress_dir(const std::string& id) const;

  // Claims DIR for `campaign`, or checks that it already belongs to it; throws
  // core::InputError("--out", DIR, ...) for a DIR holding another campaign's results.
  void claim(const CampaignSpec& campaign) const;
  // claim's checks without writing: true when the folder already holds this campaign.
  bool check_claim(const CampaignSpec& campaign) const;
  // Removes staging folders left by runs that were killed, except those holding a checkpoint
  // (`cfddem run --restart` continues them) or a finished segment's state.bin (an adaptive run
  // extends it); of several for one run, the one that saved last stays.
  void sweep_staging() const;

  RunState state(const std::string& id) const;
  std::vector<RunRecord> records(const std::vector<PlannedRun>& plan) const;

  // Moves a finished staging folder into runs/ (ok) or failed/ (not ok), replacing an
  // earlier failed attempt.
  void finish(const std::filesystem::path& staging, const std::string& id, bool ok) const;

 private:
  std::filesystem::path root_;
  std::string profile_;
};

std::string_view to_string(RunState state);

// The fingerprint stored in campaign.json: the campaign's name and base-scene/axes hash.
nlohmann::json campaign_identity(const CampaignSpec& campaign);

}  // namespace cfddem::campaign
