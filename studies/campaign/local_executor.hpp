#pragma once
// N runs at a time on this machine, each `SOLVER run scene.json --out STAGING --threads T`
// with its output in STAGING/log.txt; an adaptive profile's run then `SOLVER extend STAGING
// --duration T'` until its targets are met (adaptive_run.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include "studies/campaign/executor.hpp"

namespace cfddem::campaign {

class LocalExecutor : public Executor {
 public:
  LocalExecutor(std::string solver, int jobs, int threads_per_run);
  void execute(const std::vector<RunTask>& tasks, const ExecutionEvents& events) override;
  // One task to its end in this thread: what `cfddem-study run-task` does on a SLURM node.
  RunOutcome run_one(const RunTask& task) const;

 private:
  int solve(std::vector<std::string> args, const std::filesystem::path& log, bool append) const;

  std::string solver_;
  int jobs_;
  int threads_per_run_;
};

// The last `lines` lines of a text file (a failed run's diagnosis).
std::string tail_of(const std::filesystem::path& file, int lines);

}  // namespace cfddem::campaign
