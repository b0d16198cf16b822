#include "studies/campaign/local_executor.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <fstream>
#include <mutex>
#include <thread>

#include <fmt/format.h>

extern char** environ;

namespace cfddem::campaign {

namespace fs = std::filesystem;

std::string tail_of(const fs::path& file, int lines) {
  std::ifstream in(file);
  std::deque<std::string> last;
  for (std::string l; std::getline(in, l);) {
    last.push_back(l);
    if (static_cast<int>(last.size()) > lines) last.pop_front();
  }
  std::string out;
  for (const auto& l : last) out += (out.empty() ? "" : "\n") + l;
  return out;
}

LocalExecutor::LocalExecutor(std::string solver, int jobs, int threads_per_run)
    : solver_(std::move(solver)), jobs_(std::max(1, jobs)), threads_per_run_(std::max(1, threads_per_run)) {}

RunOutcome LocalExecutor::run_one(const RunTask& task) const {
  const auto start = std::chrono::steady_clock::now();
  const fs::path log = task.staging / "log.txt";
  std::vector<std::string> args{solver_, "run", task.scene_file.string(), "--out", task.staging.string(),
                                "--threads", std::to_string(threads_per_run_)};
  // A killed attempt left a checkpoint in this staging folder: continue it, and its log.
  const bool restart = fs::exists(task.staging / "checkpoint.bin");
  if (restart) args.emplace_back("--restart");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | (restart ? O_APPEND : O_TRUNC), 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, solver_.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  const bool waited = spawned == 0 && waitpid(pid, &status, 0) == pid;
  const int code = !waited ? 127 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const bool ok = code == 0 && fs::exists(task.staging / "summary.json");
  std::string diagnosis;
  if (spawned != 0) {
    diagnosis = fmt::format("cannot start the solver '{}'", solver_);
  } else if (!ok) {
    diagnosis = code == 0 ? "the solver exited 0 but wrote no summary.json" : tail_of(log, 5);
  }
  return {task.id, ok, code, wall, diagnosis};
}

void LocalExecutor::execute(const std::vector<RunTask>& tasks, const ExecutionEvents& events) {
  std::atomic<std::size_t> next{0};
  std::mutex report;
  const auto worker = [&] {
    for (std::size_t i; (i = next++) < tasks.size();) {
      {
        std::lock_guard<std::mutex> lock(report);
        if (events.started) events.started(tasks[i]);
      }
      const RunOutcome outcome = run_one(tasks[i]);
      std::lock_guard<std::mutex> lock(report);
      if (events.finished) events.finished(tasks[i], outcome);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(jobs_, static_cast<int>(tasks.size())); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

}  // namespace cfddem::campaign
