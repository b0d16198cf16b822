#pragma once
// Running the project's programs from tests as a user would: a shell command line, its exit
// code, stdout and stderr, and files read back whole.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "tests/scratch_folder.hpp"

namespace cfddem::test {

struct CommandResult {
  int exit_code;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `command` through /bin/sh; stderr goes through a file in `scratch`.
inline CommandResult run_command(const std::string& command, const std::filesystem::path& scratch) {
  const auto err = scratch / "stderr.txt";
  FILE* pipe = ::popen((command + " 2>'" + err.string() + "'").c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("popen failed: " + command);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, slurp(err)};
}

// A test file's scratch folder (made on first use, removed at exit) and the commands it runs there.
class Scratch {
 public:
  explicit Scratch(std::string name) : name_(std::move(name)) {}
  const std::filesystem::path& dir() const {
    if (dir_.empty()) dir_ = scratch_folder(name_);
    return dir_;
  }
  std::filesystem::path operator/(const std::string& entry) const { return dir() / entry; }
  CommandResult shell(const std::string& command) const { return run_command(command, dir()); }

 private:
  std::string name_;
  mutable std::filesystem::path dir_;
};

#ifdef CFDDEM_SOURCE_DIR
// The shipped scenes (solver/scenes/), for tests of the programs that run them.
inline const std::filesystem::path kScenes = std::filesystem::path(CFDDEM_SOURCE_DIR) / "solver" / "scenes";
#endif

// Runs `command` (its output discarded) in a process group of its own, while the test goes
// on; kill_when_entry_appears ends it there, as kill -9 of a user would.
inline pid_t start_detached(const std::string& command) {
  const std::string cmd = "exec setsid " + command + " >/dev/null 2>&1";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// Waits (up to `timeout`) until `folder` holds an entry, waits `grace` more, then kills the
// whole process group of `pid` with SIGKILL and reaps it.
inline void kill_when_entry_appears(pid_t pid, const std::filesystem::path& folder, std::chrono::milliseconds grace,
                                    std::chrono::seconds timeout = std::chrono::seconds(30)) {
  namespace fs = std::filesystem;
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!(fs::exists(folder) && !fs::is_empty(folder)) && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  std::this_thread::sleep_for(grace);
  ::kill(-pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
}

}  // namespace cfddem::test
