#pragma once
// How the runs of a campaign get executed. The local pool is the embedded default; a
// cluster scheduler is another Executor (it submits the same RunTasks and reports the same
// outcomes), so planning, the result store and reporting stay untouched.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace cfddem::campaign {

struct RunTask {
  std::string id;
  std::filesystem::path staging;     // empty folder the run writes into; holds scene.json
  std::filesystem::path scene_file;  // staging / "scene.json"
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

}  // namespace cfddem::campaign
