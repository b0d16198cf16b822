#include "studies/campaign/slurm_task_state.hpp"

#include <fstream>

#include <fmt/format.h>

#include "studies/campaign/local_executor.hpp"
#include "studies/campaign/slurm_script.hpp"

namespace cfddem::campaign {

namespace fs = std::filesystem;

namespace {

std::string with_tail(std::string what, const fs::path& file, const char* label) {
  const std::string tail = fs::exists(file) ? tail_of(file, 5) : "";
  return tail.empty() ? what : what + "; " + label + ":\n" + tail;
}

// A task that left the queue without an exit status: cancelled, timed out, node failure,
// or its script failed before the solver ran.
RunOutcome lost_outcome(const ArrayTask& t, const std::string& state, const fs::path& slurm_out) {
  std::string what = fmt::format("SLURM job {}_{} ended {} before the run finished", t.job_id, t.index, state);
  what = with_tail(what, t.task.staging / "log.txt", "log.txt");
  return {t.task.id, false, -1, 0.0, with_tail(what, slurm_out, slurm_out.filename().c_str())};
}

std::string describe(const std::string& key, const TaskInQueue& q) {
  return fmt::format("job {} {}{}", key, q.state, q.reason.empty() || q.reason == "None" ? "" : " (" + q.reason + ")");
}

}  // namespace

RunOutcome finished_outcome(const RunTask& task) {
  std::ifstream in(task.staging / kExitFile);
  int code = -1;
  long wall_ms = 0;
  in >> code >> wall_ms;
  const bool ok = code == 0 && fs::exists(task.staging / "summary.json");
  std::string diagnosis;
  if (!ok) diagnosis = code == 0 ? "the solver exited 0 but wrote no summary.json" : tail_of(task.staging / "log.txt", 5);
  return {task.id, ok, code, static_cast<double>(wall_ms) / 1000.0, diagnosis};
}

StagedRun task_state(const ArrayTask& t, const QueueView& queue, const QueueTasks& sacct, const fs::path& slurm_out) {
  StagedRun r{t.task, StagedState::unknown, "", {t.task.id, false, -1, 0.0, ""}};
  const std::string key = fmt::format("{}_{}", t.job_id, t.index);
  const auto in_queue = queue.tasks.find(key);
  if (fs::exists(t.task.staging / kExitFile)) {
    r.state = StagedState::finished;
    r.outcome = finished_outcome(t.task);
    if (in_queue != queue.tasks.end()) r.detail = describe(key, in_queue->second);
  } else if (t.job_id.empty()) {
    r.state = StagedState::written;
    r.detail = "job script written, not submitted by cfddem-study";
  } else if (!queue.available) {
    r.detail = queue.why;
  } else if (in_queue != queue.tasks.end() && (is_active(in_queue->second.state) || in_queue->second.state == "COMPLETED")) {
    // COMPLETED without exit.txt: the file is on its way through the shared file system.
    r.state = in_queue->second.state == "PENDING" ? StagedState::queued : StagedState::running;
    r.detail = describe(key, in_queue->second);
  } else {
    const auto acct = sacct.find(key);
    const TaskInQueue gone = in_queue != queue.tasks.end() ? in_queue->second
                             : acct != sacct.end()          ? acct->second
                                                            : TaskInQueue{"(no longer known to squeue or sacct)", ""};
    r.state = StagedState::lost;
    r.detail = describe(key, gone);
    r.outcome = lost_outcome(t, gone.state, slurm_out);
  }
  return r;
}

}  // namespace cfddem::campaign
