#include "studies/campaign/campaign_runner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <iterator>
#include <map>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "solver/core/atomic_output.hpp"
#include "solver/core/input_error.hpp"
#include "solver/core/json_object.hpp"
#include "studies/campaign/campaign_lock.hpp"
#include "studies/campaign/result_store.hpp"
#include "studies/campaign/run_progress.hpp"
#include "studies/campaign/run_reuse.hpp"
#include "studies/campaign/run_plan.hpp"
#include "studies/campaign/sweep_refinement.hpp"

namespace cfddem::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json plan_json(const std::vector<PlannedRun>& plan) {
  json runs = json::array();
  for (const auto& r : plan) runs.push_back({{"id", r.id}, {"parameters", r.parameters}});
  return {{"runs", runs}};
}

class Progress {
 public:
  Progress(std::ostream& out, std::size_t total, std::size_t skipped) : out_(out), total_(total), finished_(skipped) {}

  void started(const RunTask& t) {
    ++running_;
    line(fmt::format("started  {}", t.id));
  }
  void finished(const RunOutcome& o) {
    --running_;
    ++finished_;
    failed_ += !o.ok;
    wall_ += o.wall_seconds;
    ++timed_;
    line(fmt::format("{} {} in {:.1f} s", o.ok ? "done    " : "FAILED  ", o.id, o.wall_seconds));
  }

 private:
  void line(const std::string& what) {
    const std::size_t left = total_ - finished_;
    const double eta = timed_ == 0 ? 0.0 : wall_ / static_cast<double>(timed_) * static_cast<double>(left) /
                                               static_cast<double>(std::max<std::size_t>(1, running_ + (left > 0)));
    out_ << fmt::format("[{}/{} finished, {} failed, {} running{}] {}\n", finished_, total_, failed_, running_,
                        timed_ && left ? fmt::format(", ETA {:.0f} s", eta) : "", what)
         << std::flush;
  }

  std::ostream& out_;
  std::size_t total_, finished_, failed_ = 0, running_ = 0, timed_ = 0;
  double wall_ = 0.0;
};

}  // namespace

void write_plan(const fs::path& out, const std::string& profile, const std::vector<PlannedRun>& plan) {
  fs::create_directories(out / profile);
  core::write_file_atomically(out / profile / "plan.json", plan_json(plan).dump(2) + "\n");
}

void land_run(const ResultStore& store, const RunTask& t, const RunOutcome& o, const json& parameters,
              const std::string& profile) {
  json record{{"id", o.id},
              {"ok", o.ok},
              {"exit_code", o.exit_code},
              {"wall_seconds", o.wall_seconds},
              {"diagnosis", o.diagnosis},
              {"parameters", parameters},
              {"profile", profile}};
  if (const fs::path origin = t.staging / kContinuedFromFile; fs::exists(origin)) {
    record["continued_from"] = core::read_json_file(origin, kContinuedFromFile);
    fs::remove(origin);
  }
  core::write_file_atomically(t.staging / "run.json", record.dump(2) + "\n");
  store.finish(t.staging, o.id, o.ok);
}

bool RunSelection::selects(const std::string& id) const {
  return everything() ||
         std::any_of(only.begin(), only.end(), [&](const std::string& t) { return id.find(t) != std::string::npos; });
}

namespace {

// Lands a copy of `donor` as the run `r`: its files, and its run.json with this run's id and
// parameters and where it came from.
void land_reused(const ResultStore& store, const PlannedRun& r, const ReusableRun& donor, const std::string& profile,
                 std::ostream& progress) {
  const fs::path staging = store.staging_dir(r.id);
  fs::remove_all(staging);  // a killed attempt's checkpoint: the copy is the whole run
  fs::create_directories(staging);
  json record = copy_reusable(donor, r.id, staging);
  record["parameters"] = r.parameters;
  record["profile"] = profile;
  core::write_file_atomically(staging / "run.json", record.dump(2) + "\n");
  store.finish(staging, r.id, true);
  progress << fmt::format("reused   {} from {} ({})\n", r.id, donor.dir.string(), donor.why) << std::flush;
}

// Runs the plan's runs that are not done yet, copying those a `reuse_from` folder holds; adds them
// to `tally`.
void run_pending(const CampaignSpec& c, const std::vector<PlannedRun>& plan, const ResultStore& store,
                 const std::string& profile, Executor& executor, std::ostream& progress, CampaignTally& tally,
                 const std::vector<fs::path>& reuse_from) {
  std::vector<RunTask> tasks;
  std::map<std::string, const PlannedRun*> by_id;
  std::size_t skipped = 0;
  const auto& adaptive = c.profiles.at(profile).adaptive;
  for (const auto& r : plan) {
    if (store.state(r.id) == RunState::done) {
      const auto own = adaptive ? stopped_short(store.done_dir(r.id), r, *adaptive) : std::nullopt;
      if (!own) {
        ++skipped;
        continue;
      }
      const fs::path staging = store.staging_dir(r.id);
      fs::remove_all(staging);  // left over from before the run was done: the finished run is further on
      reopen(*own, staging);
      progress << fmt::format("continue {} in this folder ({})\n", r.id, own->why) << std::flush;
    }
    const auto donor = reuse_from.empty() ? std::nullopt : find_reusable(r, adaptive.get(), reuse_from);
    if (donor && !donor->continues) {
      land_reused(store, r, *donor, profile, progress);
      ++tally.reused;
      ++skipped;  // done before the executor starts: the progress counts it finished
      continue;
    }
    const fs::path staging = store.staging_dir(r.id);
    if (donor && !fs::exists(staging / kContinuedFromFile)) {
      fs::remove_all(staging);  // an attempt from scratch: the donor is further on
      fs::create_directories(staging);
      stage_continuation(*donor, staging);
      progress << fmt::format("continue {} from {} ({})\n", r.id, donor->dir.string(), donor->why) << std::flush;
    }
    fs::create_directories(staging);
    core::write_file_atomically(staging / "scene.json", r.scene.dump(2) + "\n");
    tasks.push_back({r.id, staging, staging / "scene.json", adaptive});
    by_id[r.id] = &r;
  }
  if (tally.planned == 0) tally.skipped = skipped - tally.reused;  // the first pass: what was done before this call
  tally.planned = plan.size();
  Progress bar(progress, plan.size(), skipped);
  ExecutionEvents events{[&](const RunTask& t) { bar.started(t); },
                         [&](const RunTask& t, const RunOutcome& o) {
                           land_run(store, t, o, by_id.at(o.id)->parameters, profile);
                           (o.ok ? tally.done : tally.failed) += 1;
                           bar.finished(o);
                         }};
  executor.execute(tasks, events);
}

std::vector<PlannedRun> selected(const std::vector<PlannedRun>& plan, const RunSelection& selection) {
  std::vector<PlannedRun> chosen;
  std::copy_if(plan.begin(), plan.end(), std::back_inserter(chosen),
               [&](const PlannedRun& r) { return selection.selects(r.id); });
  return chosen;
}

// The grid cells of the plan's runs on `axis`.
std::vector<std::array<int, 3>> cells_on(const std::vector<PlannedRun>& plan, const std::string& axis) {
  std::vector<std::array<int, 3>> cells;
  for (const auto& r : plan) cells.push_back(r.parameters.at(axis).at("cells").get<std::array<int, 3>>());
  return cells;
}

std::vector<double> ratios_on(const std::vector<PlannedRun>& plan, const std::string& axis, AxisKind kind) {
  std::vector<double> ratios;
  for (const auto& r : plan)
    ratios.push_back(r.parameters.at(axis).at(kind == AxisKind::domain_to_cell ? "domain_to_cell" : "cell_to_particle"));
  return ratios;
}

// refinement.json as earlier calls left it: the targets they added (planned again when a campaign
// resumes) and their rounds, which this call's rounds follow.
json read_refinement(const fs::path& file) {
  if (!fs::exists(file)) return {{"added", json::array()}, {"rounds", json::array()}};
  return core::read_json_file(file, "refinement.json");
}

// One judgement of the finished sweep: the next grid target to add, or why refinement stops; the
// round is appended to `record`.
RefinementStep refine_once(const CampaignSpec& c, const std::vector<PlannedRun>& plan, const RefineSettings& refine,
                           const CampaignTally& tally, const SweepJudge& judge, json& record) {
  const auto kind = std::find_if(c.axes.begin(), c.axes.end(), [&](const Axis& a) { return a.name == refine.axis; })->kind;
  RefinementStep step;
  analysis::CriticalRatio found;
  if (tally.failed > 0) {
    step.stopped = "a run failed: the sweep is refined once every run has finished";
  } else {
    found = judge();
    const auto taken = cells_on(plan, refine.axis);
    step = next_refinement(found, ratios_on(plan, refine.axis, kind), refine, record.at("added").size(),
                           [&](double low, double high) {
                             const auto grid = grid_between(c.base_scene, kind, low, high, taken);
                             return grid ? std::optional<double>(short_target(c.base_scene, kind, *grid)) : std::nullopt;
                           });
  }
  json round{{"runs", plan.size()}, {"found", found.found}};
  if (found.found) round["bracket"] = {found.last_failing, found.first_passing};
  round["undecided"] = found.undecided;
  round["added"] = step.target ? json(*step.target) : json(nullptr);
  record["rounds"].push_back(round);
  if (step.target) record["added"].push_back(*step.target);
  record["axis"] = refine.axis;
  record["half_width"] = refine.half_width;
  record["max_added"] = refine.max_added;
  record["stopped"] = step.stopped;
  return step;
}

}  // namespace

CampaignTally run_campaign(const CampaignSpec& campaign, const fs::path& out, const std::string& profile,
                           Executor& executor, std::ostream& progress, const PlanCheck& check, const SweepJudge& judge,
                           const RunSelection& selection, const std::vector<fs::path>& reuse_from) {
  CampaignSpec c = campaign;
  const auto refine = c.profiles.count(profile) ? c.profiles.at(profile).refine : std::nullopt;
  const fs::path refinement_file = out / profile / "refinement.json";
  json record = refine ? read_refinement(refinement_file) : json();
  // The profile's own points of the refined axis, then the added ones.
  const auto with_added = [&] {
    if (!refine) return;
    const Profile& given = campaign.profiles.at(profile);
    const auto own = given.axis_values.find(refine->axis);
    std::vector<json> values =
        own != given.axis_values.end()
            ? own->second
            : std::find_if(c.axes.begin(), c.axes.end(), [&](const Axis& a) { return a.name == refine->axis; })->values;
    for (const auto& t : record.at("added")) values.push_back(t);
    c.profiles.at(profile).axis_values[refine->axis] = values;
  };
  with_added();
  auto plan = plan_runs(c, profile);  // bad input is found before anything is written
  if (selected(plan, selection).empty())
    throw core::InputError("--only", fmt::format("{}", fmt::join(selection.only, ", ")),
                           fmt::format("matches no run of the profile '{}' (cfddem-study plan lists their ids)", profile));
  ResultStore store(out, profile);
  store.check_claim(c);
  if (check) check(plan);
  store.claim(c);
  CampaignLock lock(out);
  store.sweep_staging();
  write_plan(out, profile, plan);

  CampaignTally tally;
  for (;;) {
    run_pending(c, selected(plan, selection), store, profile, executor, progress, tally, reuse_from);
    if (!refine || !judge) break;
    if (!selection.everything()) {
      progress << fmt::format("refinement of {} waits for a call that runs the whole sweep (--only was given)\n",
                              refine->axis)
               << std::flush;
      break;
    }
    const RefinementStep step = refine_once(c, plan, *refine, tally, judge, record);
    core::write_file_atomically(refinement_file, record.dump(2) + "\n");
    if (!step.target) {
      progress << fmt::format("refinement of {} stops: {}\n", refine->axis, step.stopped) << std::flush;
      break;
    }
    progress << fmt::format("refinement of {} adds the grid target {:g}\n", refine->axis, *step.target) << std::flush;
    with_added();
    plan = plan_runs(c, profile);
    if (check) check(plan);
    write_plan(out, profile, plan);
  }
  std::error_code ec;
  fs::remove(out / profile / "staging", ec);  // only when empty: every run was moved out
  return tally;
}

json campaign_status(const fs::path& out) {
  const fs::path marker = out / "campaign.json";
  if (!fs::exists(marker)) throw core::InputError("DIR", out.string(), "holds no campaign (no campaign.json)");
  const json identity = core::read_json_file(marker, "DIR");
  json profiles = json::object();
  for (const auto& entry : fs::directory_iterator(out)) {
    const fs::path plan_file = entry.path() / "plan.json";
    if (!entry.is_directory() || !fs::exists(plan_file)) continue;
    const std::string profile = entry.path().filename().string();
    ResultStore store(out, profile);
    json runs = json::array();
    std::map<std::string, int> counts{{"done", 0}, {"failed", 0}, {"pending", 0}};
    const json plan = core::read_json_file(plan_file, "plan.json");
    // Wall seconds of the landed runs, and what the finished ones cost to compute (a reused run's
    // donor's wall time: the projection is of computing, not of copying).
    double spent = 0, done_cost = 0;
    for (const auto& r : plan.at("runs")) {
      const auto id = r.at("id").get<std::string>();
      const auto state = std::string(to_string(store.state(id)));
      ++counts[state];
      json row{{"id", id}, {"state", state}, {"parameters", r.at("parameters")}};
      if (state != "pending") {
        const fs::path folder = state == "done" ? store.done_dir(id) : store.failed_dir(id);
        const json record = fs::exists(folder / "run.json") ? core::read_json_file(folder / "run.json", "run.json") : json();
        const double wall = record.is_object() ? record.value("wall_seconds", 0.0) : 0.0;
        row["wall_seconds"] = wall;
        spent += wall;
        const bool reused = record.is_object() && record.contains("reused_from");
        if (reused) row["reused_from"] = record.at("reused_from");
        if (state == "done") done_cost += reused ? record.at("reused_from").value("wall_seconds", 0.0) : wall;
        if (state == "failed") row["diagnosis"] = record.is_object() ? record.value("diagnosis", "") : "";
      } else if (const auto staging = store.in_progress_dir(id)) {
        if (auto progress = run_progress(*staging)) row["progress"] = std::move(*progress);
      }
      runs.push_back(row);
    }
    // Hours of run wall time (one run per job slot, its threads inside), spent and, for the pending
    // runs at the finished runs' mean cost, still to come: a projection, no promise.
    const json hours{{"spent", spent / 3600.0},
                     {"projected_remaining",
                      counts["done"] > 0 ? json(done_cost / counts["done"] * counts["pending"] / 3600.0) : json(nullptr)}};
    profiles[profile] = {{"runs", runs}, {"counts", counts}, {"run_hours", hours}};
    if (const fs::path refinement = entry.path() / "refinement.json"; fs::exists(refinement)) {
      const json r = core::read_json_file(refinement, "refinement.json");
      profiles[profile]["refinement"] = {{"added", r.at("added")}, {"rounds", r.at("rounds").size()}, {"stopped", r.at("stopped")}};
    }
  }
  return {{"campaign", identity.at("name")}, {"profiles", profiles}};
}

}  // namespace cfddem::campaign
