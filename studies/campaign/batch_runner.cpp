#include "studies/campaign/batch_runner.hpp"

#include <map>
#include <ostream>
#include <set>

#include <fmt/format.h>

#include "solver/core/atomic_output.hpp"
#include "solver/core/input_error.hpp"
#include "solver/core/json_object.hpp"
#include "studies/campaign/campaign_lock.hpp"
#include "studies/campaign/campaign_runner.hpp"
#include "studies/campaign/result_store.hpp"
#include "studies/campaign/run_plan.hpp"

namespace cfddem::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::map<std::string, json> planned_parameters(const fs::path& profile_dir) {
  std::map<std::string, json> out;
  const fs::path file = profile_dir / "plan.json";
  if (!fs::exists(file)) return out;
  const json plan = core::read_json_file(file, "plan.json");
  for (const auto& r : plan.at("runs")) out[r.at("id")] = r.at("parameters");
  return out;
}

bool is_active(StagedState s) {
  return s == StagedState::queued || s == StagedState::running || s == StagedState::unknown;
}

// Lands the finished and lost tasks of one profile; `supersede` removes --dry-run stagings.
CollectTally collect_profile(const fs::path& out, const std::string& profile, const BatchExecutor& executor,
                             bool supersede, std::ostream& progress, std::set<std::string>& active) {
  const ResultStore store(out, profile);
  const auto parameters = planned_parameters(out / profile);
  CollectTally tally;
  for (const StagedRun& s : executor.survey()) {
    const std::string& id = s.task.id;
    if (is_active(s.state)) {
      ++tally.active;
      active.insert(id);
      if (s.state == StagedState::unknown) progress << fmt::format("unknown  {}: {}\n", id, s.detail);
    } else if (s.state == StagedState::written) {
      if (supersede) fs::remove_all(s.task.staging);
      tally.written += !supersede;
    } else if (store.state(id) == RunState::done) {
      fs::remove_all(s.task.staging);  // done meanwhile by another executor: the result stays
    } else {
      const auto p = parameters.find(id);
      land_run(store, s.task, s.outcome, p == parameters.end() ? json(nullptr) : p->second, profile);
      (s.outcome.ok ? tally.done : tally.failed) += 1;
      progress << fmt::format("{} {}{}\n", s.outcome.ok ? "landed  " : "FAILED  ", id,
                              s.outcome.ok ? fmt::format(" in {:.1f} s", s.outcome.wall_seconds) : ": " + s.detail);
    }
  }
  return tally;
}

void add(CollectTally& sum, const CollectTally& t) {
  sum.done += t.done;
  sum.failed += t.failed;
  sum.active += t.active;
  sum.written += t.written;
}

// The state a staged task shows in `status`.
void mark(json& row, const StagedRun& s) {
  static const std::map<StagedState, const char*> shown{
      {StagedState::queued, "pending"},    {StagedState::written, "pending"}, {StagedState::running, "running"},
      {StagedState::finished, "finished"}, {StagedState::lost, "failed"},     {StagedState::unknown, "unknown"}};
  row["state"] = shown.at(s.state);
  row["batch"] = s.detail.empty() ? std::string(to_string(s.state)) : s.detail;
  row.erase("diagnosis");
  if (s.state == StagedState::lost) row["diagnosis"] = s.outcome.diagnosis;
  if (s.state == StagedState::finished) row["ok"] = s.outcome.ok;
}

}  // namespace

SubmitTally submit_campaign(const CampaignSpec& c, const fs::path& out, const std::string& profile,
                            BatchExecutor& executor, std::ostream& progress, const PlanCheck& check) {
  const auto plan = plan_runs(c, profile);  // bad input is found before anything is written
  std::vector<std::string> ids;
  for (const auto& r : plan) ids.push_back(r.id);
  executor.check_ids(ids);
  ResultStore store(out, profile);
  store.check_claim(c);
  if (check) check(plan);
  store.claim(c);
  CampaignLock lock(out);
  write_plan(out, profile, plan);

  SubmitTally tally{plan.size(), 0, {}, 0, "", {}};
  std::set<std::string> active;
  tally.collected = collect_profile(out, profile, executor, true, progress, active);
  std::vector<const PlannedRun*> pending;
  for (const auto& r : plan) {
    if (store.state(r.id) == RunState::done) {
      ++tally.skipped;
    } else if (!active.count(r.id)) {
      pending.push_back(&r);
    }
  }
  if (pending.empty()) return tally;
  const fs::path root = executor.staging_root();
  std::vector<RunTask> tasks;
  for (const PlannedRun* r : pending) {
    const fs::path staging = root / r->id;
    fs::create_directories(staging);
    core::write_file_atomically(staging / "scene.json", r->scene.dump(2) + "\n");
    const auto& adaptive = c.profiles.at(profile).adaptive;
    if (adaptive) core::write_file_atomically(staging / kAdaptiveSettingsFile, settings_json(*adaptive).dump(2) + "\n");
    tasks.push_back({r->id, staging, staging / "scene.json", adaptive});
  }
  tally.job_id = executor.submit(tasks);
  tally.submitted = tasks.size();
  tally.script = executor.last_script();
  return tally;
}

CollectTally collect_campaign(const fs::path& out, const BatchExecutorFor& executor_for, std::ostream& progress) {
  if (!fs::exists(out / "campaign.json")) throw core::InputError("DIR", out.string(), "holds no campaign (no campaign.json)");
  CampaignLock lock(out);
  CollectTally sum;
  for (const auto& entry : fs::directory_iterator(out)) {
    if (!entry.is_directory() || !fs::exists(entry.path() / "plan.json")) continue;
    const auto executor = executor_for(entry.path());
    std::set<std::string> active;
    if (executor) add(sum, collect_profile(out, entry.path().filename().string(), *executor, false, progress, active));
  }
  return sum;
}

void add_batch_states(json& status, const fs::path& out, const BatchExecutorFor& executor_for) {
  for (auto& [profile, p] : status.at("profiles").items()) {
    const auto executor = executor_for(out / profile);
    if (!executor) continue;
    std::map<std::string, StagedRun> staged;
    for (auto& s : executor->survey()) staged.emplace(s.task.id, std::move(s));
    json counts{{"done", 0}, {"failed", 0}, {"pending", 0}, {"running", 0}, {"finished", 0}};
    for (auto& row : p.at("runs")) {
      const auto it = staged.find(row.at("id").get<std::string>());
      if (it != staged.end() && row.at("state") != "done") mark(row, it->second);
      counts[row.at("state").get<std::string>()] = counts.value(row.at("state").get<std::string>(), 0) + 1;
    }
    p["counts"] = counts;
  }
}

}  // namespace cfddem::campaign
