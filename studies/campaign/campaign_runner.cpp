#include "studies/campaign/campaign_runner.hpp"

#include <chrono>
#include <map>
#include <ostream>

#include <fmt/format.h>

#include "solver/core/atomic_output.hpp"
#include "solver/core/json_object.hpp"
#include "studies/campaign/campaign_lock.hpp"
#include "studies/campaign/result_store.hpp"
#include "studies/campaign/run_plan.hpp"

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
  const json record{{"id", o.id},
                    {"ok", o.ok},
                    {"exit_code", o.exit_code},
                    {"wall_seconds", o.wall_seconds},
                    {"diagnosis", o.diagnosis},
                    {"parameters", parameters},
                    {"profile", profile}};
  core::write_file_atomically(t.staging / "run.json", record.dump(2) + "\n");
  store.finish(t.staging, o.id, o.ok);
}

CampaignTally run_campaign(const CampaignSpec& c, const fs::path& out, const std::string& profile, Executor& executor,
                           std::ostream& progress, const PlanCheck& check) {
  const auto plan = plan_runs(c, profile);  // bad input is found before anything is written
  ResultStore store(out, profile);
  store.check_claim(c);
  if (check) check(plan);
  store.claim(c);
  CampaignLock lock(out);
  store.sweep_staging();
  write_plan(out, profile, plan);

  CampaignTally tally{plan.size(), 0, 0, 0};
  std::vector<RunTask> tasks;
  std::map<std::string, const PlannedRun*> by_id;
  for (const auto& r : plan) {
    if (store.state(r.id) == RunState::done) {
      ++tally.skipped;
      continue;
    }
    const fs::path staging = store.staging_dir(r.id);
    fs::create_directories(staging);
    core::write_file_atomically(staging / "scene.json", r.scene.dump(2) + "\n");
    tasks.push_back({r.id, staging, staging / "scene.json", c.profiles.at(profile).adaptive});
    by_id[r.id] = &r;
  }
  Progress bar(progress, plan.size(), tally.skipped);
  ExecutionEvents events{[&](const RunTask& t) { bar.started(t); },
                         [&](const RunTask& t, const RunOutcome& o) {
                           land_run(store, t, o, by_id.at(o.id)->parameters, profile);
                           (o.ok ? tally.done : tally.failed) += 1;
                           bar.finished(o);
                         }};
  executor.execute(tasks, events);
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
    double spent = 0, done_wall = 0;  // wall seconds of the landed runs, and of the finished ones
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
        if (state == "done") done_wall += wall;
        if (state == "failed") row["diagnosis"] = record.is_object() ? record.value("diagnosis", "") : "";
      }
      runs.push_back(row);
    }
    // Hours of run wall time (one run per job slot, its threads inside), spent and, for the pending
    // runs at the finished runs' mean, still to come: a projection, no promise.
    const json hours{{"spent", spent / 3600.0},
                     {"projected_remaining",
                      counts["done"] > 0 ? json(done_wall / counts["done"] * counts["pending"] / 3600.0) : json(nullptr)}};
    profiles[profile] = {{"runs", runs}, {"counts", counts}, {"run_hours", hours}};
  }
  return {{"campaign", identity.at("name")}, {"profiles", profiles}};
}

}  // namespace cfddem::campaign
