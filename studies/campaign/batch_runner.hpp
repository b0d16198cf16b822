#pragma once
// A campaign through a batch executor (a cluster scheduler): submit the runs that are
// neither done nor still in the queue, and later land what has finished in the result
// store (runs/ or failed/, by one rename each, as run_campaign does).
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "studies/campaign/campaign_spec.hpp"
#include "studies/campaign/executor.hpp"
#include "studies/campaign/run_plan.hpp"

namespace cfddem::campaign {

struct CollectTally {
  std::size_t done = 0;     // landed in runs/ now
  std::size_t failed = 0;   // landed in failed/ now (with the diagnosis)
  std::size_t active = 0;   // still queued, running, or not to be asked about
  std::size_t written = 0;  // staged by a --dry-run, never submitted by cfddem-study
};

struct SubmitTally {
  std::size_t planned = 0;
  std::size_t skipped = 0;    // done before this call
  CollectTally collected;     // what the look before submitting landed or left running
  std::size_t submitted = 0;  // runs in the new job (missing and failed ones)
  std::string job_id;         // empty: nothing submitted, or --dry-run
  std::filesystem::path script;
};

// Plans `profile`, claims and locks `out`, writes `<profile>/plan.json`, lands what earlier
// jobs finished, then stages and submits every run not done and not still in the queue
// (unsubmitted --dry-run stagings are replaced). Bad input is refused before anything is written.
SubmitTally submit_campaign(const CampaignSpec& campaign, const std::filesystem::path& out, const std::string& profile,
                            BatchExecutor& executor, std::ostream& progress, const PlanCheck& check = {});

// The batch executor for a profile folder, or null when it holds no batch submissions.
using BatchExecutorFor = std::function<std::unique_ptr<BatchExecutor>(const std::filesystem::path& profile_dir)>;

// Locks `out` and lands every finished or lost task of every profile.
CollectTally collect_campaign(const std::filesystem::path& out, const BatchExecutorFor& executor_for,
                              std::ostream& progress);

// Adds to campaign_status(out) what the batch executor knows of runs not done: pending
// (queued or only written), running, finished (not collected yet), failed (lost, with the
// diagnosis) or unknown, each with the scheduler's word under "batch".
void add_batch_states(nlohmann::json& status, const std::filesystem::path& out, const BatchExecutorFor& executor_for);

}  // namespace cfddem::campaign
