#include "studies/campaign/local_executor.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

#include <atomic>
#include <chrono>
#include <cstring>
#include <deque>
#include <fstream>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "solver/core/atomic_output.hpp"
#include "solver/core/json_object.hpp"

namespace cfddem::campaign {

namespace fs = std::filesystem;

namespace {

// Starts the solver with stdin from /dev/null and stdout and stderr into `log`; returns its pid, or
// -errno when it could not be started (exec's errno comes back through a close-on-exec pipe).
// The solver dies with the runner: PR_SET_PDEATHSIG sends it SIGTERM when the thread that started it
// ends, which it does only when the runner dies (by any signal, SIGKILL included); so no run goes on
// orphaned, writing into a campaign nobody runs. Between fork and exec only async-signal-safe calls.
pid_t spawn_solver(std::vector<char*>& argv, const fs::path& log, bool append) {
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC), 0644);
  if (log_fd < 0) return -errno;
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) {
    const int e = errno;
    ::close(log_fd);
    return -e;
  }
  const pid_t runner = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != runner) ::_exit(128 + SIGTERM);  // the runner died before prctl took effect
    const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (null_fd >= 0 && ::dup2(null_fd, 0) >= 0 && ::dup2(log_fd, 1) >= 0 && ::dup2(log_fd, 2) >= 0)
      ::execv(argv[0], argv.data());
    const int e = errno;
    [[maybe_unused]] const auto n = ::write(report[1], &e, sizeof e);
    ::_exit(127);
  }
  const int fork_errno = errno;
  ::close(log_fd);
  ::close(report[1]);
  int exec_errno = 0;
  ssize_t got;
  while ((got = ::read(report[0], &exec_errno, sizeof exec_errno)) < 0 && errno == EINTR) {
  }
  ::close(report[0]);
  if (pid < 0) return -fork_errno;
  if (got == static_cast<ssize_t>(sizeof exec_errno)) {
    ::waitpid(pid, nullptr, 0);
    return -exec_errno;
  }
  return pid;
}

}  // namespace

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

// Runs the solver with `args` (after argv[0]) to the end, its output appended to `log` or replacing
// it; returns its exit code, or -errno when it could not be started.
int LocalExecutor::solve(std::vector<std::string> args, const fs::path& log, bool append) const {
  args.insert(args.begin(), solver_);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = spawn_solver(argv, log, append);
  if (pid <= 0) return pid;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

RunOutcome LocalExecutor::run_one(const RunTask& task) const {
  const auto start = std::chrono::steady_clock::now();
  const fs::path log = task.staging / "log.txt";
  const std::string threads = std::to_string(threads_per_run_);
  std::vector<std::string> args{"run", task.scene_file.string(), "--out", task.staging.string(), "--threads", threads};
  if (task.adaptive) args.emplace_back("--keep-state");
  // A killed attempt left a checkpoint in this staging folder: continue it, and its log. An adaptive
  // run killed after its first segment goes on from the state it kept. state.bin is written only as
  // a segment ends, so a checkpoint beside it is an extension's: it continues with the extended
  // scene that segment wrote (its duration and window), not with the first segment's.
  const bool restart = fs::exists(task.staging / "checkpoint.bin");
  const bool kept_state = fs::exists(task.staging / "state.bin");
  const bool resume_adaptive = task.adaptive && !restart && kept_state;
  if (restart) args.emplace_back("--restart");
  if (restart && kept_state) args[1] = (task.staging / "resolved_scene.json").string();
  int code = resume_adaptive ? 0 : solve(args, log, restart);
  bool ok = code == 0 && fs::exists(task.staging / "summary.json");
  std::string diagnosis;
  if (code < 0) diagnosis = fmt::format("cannot start the solver '{}' ({})", solver_, std::strerror(-code));
  if ((ok || resume_adaptive) && task.adaptive) {
    const auto extend = [&](double duration) {
      return code = solve({"extend", task.staging.string(), "--duration", fmt::format("{:.17g}", duration), "--threads",
                           threads},
                          log, true);
    };
    const double first_duration =
        core::read_json_file(task.scene_file, "scene.json").at("time").at("duration").get<double>();
    const AdaptiveResult result = continue_until_precise(task.staging, *task.adaptive, first_duration, extend);
    core::write_file_atomically(task.staging / "adaptive.json", to_json(result, *task.adaptive).dump(2) + "\n");
    ok = result.ok && code == 0;
    if (!ok) diagnosis = result.stopped + ": " + tail_of(log, 5);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!ok && diagnosis.empty()) diagnosis = code == 0 ? "the solver exited 0 but wrote no summary.json" : tail_of(log, 5);
  return {task.id, ok, code < 0 ? 127 : code, wall, diagnosis};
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
