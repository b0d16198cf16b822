#include "studies/campaign/slurm_executor.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "solver/core/atomic_output.hpp"
#include "solver/core/json_object.hpp"
#include "studies/campaign/external_command.hpp"
#include "studies/campaign/slurm_queue.hpp"
#include "studies/campaign/slurm_task_state.hpp"

namespace cfddem::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kSubmissions = "submissions.json";

fs::path submission_folder(const fs::path& folder, int number) { return folder / fmt::format("submit-{}", number); }

// The job id of `sbatch --parsable`: "<id>" or "<id>;<cluster>".
std::string parsable_job_id(const std::string& out) {
  const std::string id = out.substr(0, out.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw std::runtime_error(fmt::format("sbatch printed no job id (got '{}')", out));
  }
  return id;
}

}  // namespace

fs::path slurm_folder(const fs::path& profile_dir) { return profile_dir / "slurm"; }

std::unique_ptr<BatchExecutor> slurm_executor_for(const fs::path& profile_dir) {
  if (!fs::exists(slurm_folder(profile_dir) / kSubmissions)) return nullptr;
  return std::make_unique<SlurmExecutor>(slurm_folder(profile_dir), SlurmArrayJob{}, true);
}

SlurmExecutor::SlurmExecutor(const fs::path& folder, SlurmArrayJob job, bool dry_run)
    : folder_(fs::absolute(folder).lexically_normal()), job_(std::move(job)), dry_run_(dry_run) {}

json SlurmExecutor::submissions() const {
  const fs::path file = folder_ / kSubmissions;
  return fs::exists(file) ? core::read_json_file(file, kSubmissions) : json{{"submissions", json::array()}};
}

void SlurmExecutor::record(const json& s) const {
  fs::create_directories(folder_);
  core::write_file_atomically(folder_ / kSubmissions, s.dump(2) + "\n");
}

void SlurmExecutor::check_ids(const std::vector<std::string>& ids) const {
  validate(job_.options);
  for (const auto& id : ids) validate_run_id(id);
}

fs::path SlurmExecutor::staging_root() {
  int last = 0;
  const json all = submissions();
  for (const auto& s : all.at("submissions")) last = std::max(last, s.at("number").get<int>());
  next_ = last + 1;
  const fs::path root = submission_folder(folder_, next_);
  fs::remove_all(root);  // left by a submission that died before it was recorded
  fs::create_directories(root);
  return root;
}

std::string SlurmExecutor::sbatch(const fs::path& script) const {
  const auto r = run_external({"sbatch", "--parsable", "--chdir=" + script.parent_path().string(), script.string()});
  if (!r.started) throw std::runtime_error("sbatch not found: is this a SLURM login node? (--dry-run writes the script only)");
  if (r.exit_code != 0) throw std::runtime_error(fmt::format("sbatch refused the job (exit {}): {}", r.exit_code, r.err));
  return parsable_job_id(r.out);
}

std::string SlurmExecutor::submit(const std::vector<RunTask>& tasks) {
  if (next_ == 0) throw std::logic_error("SlurmExecutor::submit before staging_root");
  SlurmArrayJob job = job_;
  job.adaptive = !tasks.empty() && tasks.front().adaptive != nullptr;  // one profile's tasks
  json ids = json::array();
  for (const auto& t : tasks) {
    job.staging.push_back(t.staging);
    ids.push_back(t.id);
  }
  const fs::path root = submission_folder(folder_, next_);
  last_script_ = root / "job.sh";
  core::write_file_atomically(last_script_, slurm_array_script(job));
  // Recorded before sbatch, so tasks of a job that outlives a crash here are never overwritten.
  json all = submissions();
  all.at("submissions").push_back({{"number", next_}, {"job_id", nullptr}, {"script", last_script_.string()}, {"runs", ids}});
  record(all);
  if (dry_run_) return "";
  std::string id;
  try {
    id = sbatch(last_script_);
  } catch (...) {
    all.at("submissions").erase(all.at("submissions").size() - 1);
    record(all);
    fs::remove_all(root);
    throw;
  }
  all.at("submissions").back()["job_id"] = id;
  record(all);
  return id;
}

std::vector<StagedRun> SlurmExecutor::survey() const {
  const json all = submissions();
  std::vector<ArrayTask> tasks;
  std::vector<std::string> jobs;
  for (const auto& s : all.at("submissions")) {
    const std::string job = s.at("job_id").is_string() ? s.at("job_id").get<std::string>() : "";
    if (!job.empty()) jobs.push_back(job);
    const auto& runs = s.at("runs");
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const auto id = runs[i].get<std::string>();
      const fs::path staging = submission_folder(folder_, s.at("number").get<int>()) / id;
      if (fs::exists(staging)) tasks.push_back({{id, staging, staging / "scene.json"}, job, i});
    }
  }
  const bool submitted = std::any_of(tasks.begin(), tasks.end(), [](const ArrayTask& t) { return !t.job_id.empty(); });
  const QueueView queue = submitted ? query_squeue() : QueueView{};
  QueueTasks sacct;
  bool sacct_asked = false;
  std::vector<StagedRun> out;
  for (const auto& t : tasks) {
    const bool gone = !t.job_id.empty() && queue.available && !fs::exists(t.task.staging / kExitFile) &&
                      !queue.tasks.count(fmt::format("{}_{}", t.job_id, t.index));
    if (gone && !sacct_asked) {
      sacct = query_sacct(jobs);
      sacct_asked = true;
    }
    const fs::path slurm_out = t.task.staging.parent_path() / fmt::format("slurm-{}_{}.out", t.job_id, t.index);
    out.push_back(task_state(t, queue, sacct, slurm_out));
  }
  return out;
}

}  // namespace cfddem::campaign
