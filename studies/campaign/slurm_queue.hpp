#pragma once
// What the SLURM queue says about the array tasks of a campaign's jobs: squeue for jobs it
// still knows (active ones, and finished ones for MinJobAge), sacct where accounting is on.
#include <map>
#include <string>
#include <vector>

namespace cfddem::campaign {

struct TaskInQueue {
  std::string state;   // PENDING, RUNNING, COMPLETED, CANCELLED by 0, TIMEOUT, ...
  std::string reason;  // squeue's reason (Resources, Priority, None), or sacct's exit code
};

// Keyed by "<job>_<index>".
using QueueTasks = std::map<std::string, TaskInQueue>;

// Lines of `squeue -h -r -o %i|%T|%r` (see squeue_command()).
QueueTasks parse_squeue(const std::string& text);
// Lines of `sacct -n -P -X -o JobID,State,ExitCode`.
QueueTasks parse_sacct(const std::string& text);

// Whether a task in this state may still write its results.
bool is_active(const std::string& state);

std::vector<std::string> squeue_command();
std::vector<std::string> sacct_command(const std::vector<std::string>& job_ids);

struct QueueView {
  bool available = false;
  std::string why;  // when not available: squeue's complaint
  QueueTasks tasks;
};

// This user's array tasks as squeue lists them (all states it still holds).
QueueView query_squeue();
// The tasks of `job_ids` as sacct lists them; empty where accounting is off.
QueueTasks query_sacct(const std::vector<std::string>& job_ids);

}  // namespace cfddem::campaign
