#pragma once
// Runs a campaign's pending runs through an executor into its result store, and reports
// where a campaign stands.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/analysis/critical_ratio.hpp"
#include "studies/campaign/campaign_spec.hpp"
#include "studies/campaign/executor.hpp"
#include "studies/campaign/result_store.hpp"
#include "studies/campaign/run_plan.hpp"

namespace cfddem::campaign {

struct CampaignTally {
  std::size_t planned = 0;
  std::size_t skipped = 0;  // already done before this call
  std::size_t done = 0;     // finished now
  std::size_t failed = 0;   // failed now
  std::size_t reused = 0;   // copied now from another folder (run_reuse.hpp)
};

// The runs one call executes: every pending one, or, when `only` is not empty, those whose id
// contains one of its texts. A machine replaced between sessions loses the runs it had not finished,
// so a user runs first the ones that fit in the time the machine has; the sweep is refined only
// once a call selects all of it.
struct RunSelection {
  std::vector<std::string> only;
  bool everything() const { return only.empty(); }
  bool selects(const std::string& id) const;
};

// The critical ratio of a profile's finished runs, judged as the report judges them
// (reports/criteria/sweep_verdicts.hpp); given by the program, which may read result files.
using SweepJudge = std::function<analysis::CriticalRatio()>;

// Plans `profile`, claims and locks `out`, writes `<profile>/plan.json`, then executes every
// run that is not done yet (failed ones are retried). Progress lines go to `progress`. A profile
// that refines its sweep (sweep_refinement.hpp) then asks `judge` for the critical ratio, adds a grid
// target, runs it and asks again, recording each round in `<profile>/refinement.json`; without a
// judge, or with a selection of some runs only, it runs its planned (selected) points only.
// A selection that matches no planned run is refused (InputError) before anything is written.
// A pending run that a finished run in one of `reuse_from` repeats exactly (run_reuse.hpp) is copied
// from there with a "reused_from" entry in its run.json, not run. A finished adaptive run of `out`
// that today's rule would not have stopped where it stopped (run_reuse.hpp's stopped_short) goes on
// from its kept state in place, with a "continued_from" entry naming its own earlier record.
CampaignTally run_campaign(const CampaignSpec& campaign, const std::filesystem::path& out, const std::string& profile,
                           Executor& executor, std::ostream& progress, const PlanCheck& check = {},
                           const SweepJudge& judge = {}, const RunSelection& selection = {},
                           const std::vector<std::filesystem::path>& reuse_from = {});

// Writes `<profile>/plan.json`: the ids and parameters of the profile's runs.
void write_plan(const std::filesystem::path& out, const std::string& profile, const std::vector<PlannedRun>& plan);

// Writes a finished task's run.json into its staging folder and moves the folder into runs/
// or failed/ of `store`: how every executor's results land.
void land_run(const ResultStore& store, const RunTask& task, const RunOutcome& outcome,
              const nlohmann::json& parameters, const std::string& profile);

// Per-run state of every profile planned in `out`: {"campaign", "profiles": {name: {...}}}.
nlohmann::json campaign_status(const std::filesystem::path& out);

}  // namespace cfddem::campaign
