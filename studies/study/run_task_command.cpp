#include "studies/study/run_task_command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "solver/core/json_object.hpp"
#include "studies/campaign/adaptive_run.hpp"
#include "studies/campaign/local_executor.hpp"

namespace cfddem::study {

namespace fs = std::filesystem;

namespace {

struct RunTaskArgs {
  std::string staging, solver = "cfddem";
  int threads = 1;
};

int run_task(const RunTaskArgs& a) {
  const fs::path staging = fs::absolute(a.staging).lexically_normal();
  if (!fs::is_regular_file(staging / "scene.json"))
    throw core::InputError("STAGING", a.staging, "holds no scene.json (a staged run's folder)");
  if (a.threads < 1) throw core::InputError("--threads", std::to_string(a.threads), "must be at least 1");
  campaign::RunTask task{staging.filename().string(), staging, staging / "scene.json"};
  const fs::path settings = staging / campaign::kAdaptiveSettingsFile;
  if (fs::exists(settings))
    task.adaptive = std::make_shared<const campaign::AdaptiveSettings>(
        campaign::settings_from_json(core::read_json_file(settings, settings.string()), campaign::kAdaptiveSettingsFile));
  const campaign::RunOutcome outcome = campaign::LocalExecutor(a.solver, 1, a.threads).run_one(task);
  std::cout << fmt::format("{} {} in {:.1f} s{}\n", outcome.ok ? "done" : "FAILED", outcome.id, outcome.wall_seconds,
                           outcome.ok ? "" : ": " + outcome.diagnosis);
  return outcome.ok ? 0 : (outcome.exit_code != 0 ? outcome.exit_code : 1);
}

}  // namespace

std::function<int()> add_run_task_command(CLI::App& app) {
  auto args = std::make_shared<RunTaskArgs>();
  auto* cmd = app.add_subcommand("run-task", "run one staged run to its end, extensions included (an adaptive "
                                             "profile's SLURM task)");
  cmd->add_option("STAGING", args->staging, "the run's staging folder (scene.json, and adaptive_settings.json if adaptive)")
      ->required();
  cmd->add_option("--solver", args->solver, "the cfddem program (default: cfddem on PATH)");
  cmd->add_option("--threads", args->threads, "solver threads (default 1)");
  return [cmd, args] { return *cmd ? run_task(*args) : 0; };
}

}  // namespace cfddem::study
