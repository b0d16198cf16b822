#pragma once
// Campaign runs as SLURM job arrays (README "Campaigns on a cluster"). Its folder, beside the
// profile's runs/ and failed/ on the shared file system:
//   <profile>/slurm/submissions.json    every submission: number, job id (null: not submitted), run ids
//   <profile>/slurm/submit-<n>/job.sh   its job-array script (task i = runs[i])
//   <profile>/slurm/submit-<n>/<id>/    task i's staging folder: scene.json, the solver's files,
//                                       log.txt, and exit.txt once it has finished
//   <profile>/slurm/submit-<n>/slurm-<job>_<i>.out   what SLURM caught of the task script itself
// The campaign runner lands a staging folder into runs/ or failed/ by one rename.
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "studies/campaign/executor.hpp"
#include "studies/campaign/slurm_script.hpp"

namespace cfddem::campaign {

class SlurmExecutor : public BatchExecutor {
 public:
  // `job` gives the name, solver and options of later submissions (its staging is ignored).
  SlurmExecutor(const std::filesystem::path& folder, SlurmArrayJob job, bool dry_run);

  void check_ids(const std::vector<std::string>& ids) const override;
  std::filesystem::path staging_root() override;
  std::string submit(const std::vector<RunTask>& tasks) override;
  std::vector<StagedRun> survey() const override;
  std::filesystem::path last_script() const override { return last_script_; }

 private:
  nlohmann::json submissions() const;
  void record(const nlohmann::json& submissions) const;
  std::string sbatch(const std::filesystem::path& script) const;

  std::filesystem::path folder_;
  SlurmArrayJob job_;
  bool dry_run_;
  int next_ = 0;  // number of the submission staging_root() opened
  std::filesystem::path last_script_;
};

// <profile_dir>/slurm
std::filesystem::path slurm_folder(const std::filesystem::path& profile_dir);

// A SlurmExecutor for surveying the profile's submissions, or null when it has none.
std::unique_ptr<BatchExecutor> slurm_executor_for(const std::filesystem::path& profile_dir);

}  // namespace cfddem::campaign
