#include "studies/campaign/solver_precheck.hpp"

#include <unistd.h>

#include <filesystem>

#include <fmt/format.h>

#include "solver/core/atomic_output.hpp"
#include "solver/core/input_error.hpp"
#include "studies/campaign/external_command.hpp"

namespace cfddem::campaign {

namespace fs = std::filesystem;
using core::InputError;

namespace {

void check_solver_path(const std::string& solver) {
  if (solver.find('/') == std::string::npos) return;  // a bare name is looked up on PATH when run
  std::error_code ec;
  if (!fs::exists(solver, ec)) throw InputError("--solver", solver, "does not exist");
  if (fs::is_directory(solver, ec)) throw InputError("--solver", solver, "is a folder, not the cfddem program");
  if (::access(solver.c_str(), X_OK) != 0) throw InputError("--solver", solver, "is not executable");
}

// The solver's one line without its program prefix ("cfddem: ").
std::string message_of(std::string err) {
  while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
  if (const auto nl = err.rfind('\n'); nl != std::string::npos) err.erase(0, nl + 1);
  if (err.rfind("cfddem: ", 0) == 0) err.erase(0, 8);
  return err;
}

// A private folder for the scenes, removed however the check ends.
struct ScratchFolder {
  ScratchFolder() {
    char name[] = "/tmp/cfddem-precheck-XXXXXX";
    if (::mkdtemp(name) == nullptr) throw std::runtime_error("cannot create a temporary folder for the run checks");
    path = name;
  }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  fs::path path;
};

}  // namespace

void check_runs_with_solver(const std::vector<PlannedRun>& runs, const std::string& solver) {
  check_solver_path(solver);
  const ScratchFolder scratch;
  for (const auto& run : runs) {
    const fs::path scene = scratch.path / (run.id + ".json");
    core::write_file_atomically(scene, run.scene.dump(2) + "\n");
    const CommandOutput r = run_external({solver, "check", scene.string()});
    if (!r.started) throw InputError("--solver", solver, "cannot be started");
    if (r.exit_code == 0) continue;
    std::string said = message_of(r.err);
    for (std::size_t at; (at = said.find(scene.string())) != std::string::npos;) said.replace(at, scene.string().size(), "scene.json");
    if (r.exit_code == 2 && !said.empty())
      throw InputError(fmt::format("campaign run {}", run.id), "scene.json", "is refused by the solver: " + said);
    throw InputError("--solver", solver,
                     fmt::format("is not a cfddem solver that can check scenes: `check` exited {}{}", r.exit_code,
                                 said.empty() ? "" : " (" + said + ")"));
  }
}

}  // namespace cfddem::campaign
