#pragma once
// Where one array task stands, from its staging folder and what the queue says. The queue is
// asked before the folder is looked at, so a task that finishes in between reads as running
// (and finished on the next look), never as lost.
#include <string>

#include "studies/campaign/executor.hpp"
#include "studies/campaign/slurm_queue.hpp"

namespace cfddem::campaign {

struct ArrayTask {
  RunTask task;
  std::string job_id;  // empty: never submitted (dry run)
  std::size_t index;   // its SLURM_ARRAY_TASK_ID
};

// `sacct` is consulted for tasks squeue no longer lists; `slurm_out` is what SLURM caught of
// the task script (slurm-<job>_<i>.out), quoted in a lost task's diagnosis.
StagedRun task_state(const ArrayTask& t, const QueueView& queue, const QueueTasks& sacct,
                     const std::filesystem::path& slurm_out);

// The outcome of a finished task from its exit.txt, summary.json and log.txt.
RunOutcome finished_outcome(const RunTask& task);

}  // namespace cfddem::campaign
