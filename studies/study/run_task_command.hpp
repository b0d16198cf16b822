#pragma once
// `cfddem-study run-task STAGING --solver CFDDEM --threads N`: one staged run to its end as the local
// executor runs it (studies/campaign/local_executor.hpp): `cfddem run`, or `--restart` from a killed
// attempt's checkpoint, then, when the folder holds adaptive_settings.json, its extensions until its
// precision targets are met (adaptive.json). What an adaptive profile's SLURM array task runs.
#include <CLI/CLI.hpp>

#include <functional>

namespace cfddem::study {

// Adds the subcommand to `app`; the returned callback runs it once CLI11 has parsed and returns its
// exit code (0 when the run finished, the solver's code or 1 otherwise).
std::function<int()> add_run_task_command(CLI::App& app);

}  // namespace cfddem::study
