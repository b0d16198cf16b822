#pragma once
// How the runs of a campaign get executed. The local pool (Executor) is the embedded
// default; a cluster scheduler is a BatchExecutor: it is handed the same RunTasks, outlives
// this process, and reports the same outcomes later, so planning, the result store and
// reporting stay untouched.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "studies/campaign/adaptive_run.hpp"

namespace cfddem::campaign {

struct RunTask {
  std::string id;
  std::filesystem::path staging;     // empty folder the run writes into; holds scene.json
  std::filesystem::path scene_file;  // staging / "scene.json"
  // An adaptive profile's settings (adaptive_run.hpp): the run keeps its state and goes on until its
  // targets are met. Null for a fixed-duration run.
  std::shared_ptr<const AdaptiveSettings> adaptive = nullptr;
};

struct RunOutcome {
  std::string id;
  bool ok;
  int exit_code;
  double wall_seconds;
  std::string diagnosis;  // why it failed (last lines of its log), empty when ok
};

// Called from worker threads, serialised by the executor.
struct ExecutionEvents {
  std::function<void(const RunTask&)> started;
  std::function<void(const RunTask&, const RunOutcome&)> finished;
};

class Executor {
 public:
  virtual ~Executor() = default;
  virtual void execute(const std::vector<RunTask>& tasks, const ExecutionEvents& events) = 0;
};

// Where a task handed to a batch executor stands, as far as the scheduler and its staging
// folder tell.
enum class StagedState {
  queued,    // waiting in the scheduler's queue
  running,   // started, no exit status yet
  finished,  // exit status written: ready to land in the result store
  lost,      // gone from the queue without an exit status (cancelled, timed out, node lost)
  written,   // staged and its job script written, never submitted by cfddem-study (--dry-run)
  unknown,   // the scheduler could not be asked
};

struct StagedRun {
  RunTask task;
  StagedState state;
  std::string detail;  // the scheduler's word: "job 12_1 PENDING (Resources)", "CANCELLED", ...
  RunOutcome outcome;  // for finished and lost
};

// Runs that outlive this process (a cluster scheduler): the campaign runner stages tasks in
// staging_root() / id, submit() hands them over and returns, and a later survey() says
// which have finished so that they land in the result store exactly as execute()'s do.
class BatchExecutor {
 public:
  virtual ~BatchExecutor() = default;
  // Throws core::InputError for run ids the scheduler cannot take; called before anything is written.
  virtual void check_ids(const std::vector<std::string>& ids) const = 0;
  // An empty folder for the tasks of the next submission (task.staging = it / id).
  virtual std::filesystem::path staging_root() = 0;
  // Submits the tasks staged under staging_root(); returns the scheduler's job id, or ""
  // when the job was only written (dry run). Throws std::runtime_error when refused.
  virtual std::string submit(const std::vector<RunTask>& tasks) = 0;
  // Every staged task whose folder is still in place (not landed yet).
  virtual std::vector<StagedRun> survey() const = 0;
  // The job script of the last submission.
  virtual std::filesystem::path last_script() const = 0;
};

inline std::string_view to_string(StagedState state) {
  switch (state) {
    case StagedState::queued: return "queued";
    case StagedState::running: return "running";
    case StagedState::finished: return "finished";
    case StagedState::lost: return "lost";
    case StagedState::written: return "written";
    case StagedState::unknown: return "unknown";
  }
  return "?";
}

}  // namespace cfddem::campaign
