#pragma once
// The job-array script of one SLURM submission (README "Campaigns on a cluster"): array task
// i runs `SOLVER run STAGING_i/scene.json --out STAGING_i --threads N` with its output in
// STAGING_i/log.txt (an adaptive profile's task: `STUDY run-task STAGING_i`), then writes STAGING_i/exit.txt ("<exit code> <wall ms>") by one rename,
// its last act. Every path and id in the shell body is single-quoted; the #SBATCH lines hold
// only validated values, since sbatch reads them with its own, quote-blind parser.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace cfddem::campaign {

struct SlurmOptions {
  std::string partition;                // empty: the cluster's default
  std::string time_limit;               // [D-]HH:MM:SS, empty: the partition's default
  int cpus_per_run = 1;                 // --cpus-per-task, and the solver's --threads
  std::vector<std::string> sbatch_args; // extra #SBATCH lines, e.g. --account=bed
};

struct SlurmArrayJob {
  std::string name;                            // job name (sanitised to [A-Za-z0-9_.-])
  std::string solver;                          // the cfddem program on the nodes
  // An adaptive profile's tasks run `STUDY run-task STAGING_i --solver SOLVER --threads N` instead
  // (the run, then its extensions until its targets are met, as on this machine); `study` is the
  // cfddem-study program on the nodes.
  bool adaptive = false;
  std::string study;
  std::vector<std::filesystem::path> staging;  // absolute; task i stages in staging[i]
  SlurmOptions options;
};

// Throws core::InputError("--partition" / "--time" / "--cpus-per-run" / "--sbatch-arg", ...).
void validate(const SlurmOptions& options);

// Throws core::InputError("run id", id, ...) unless `id` is [A-Za-z0-9_.-]+, not starting
// with '.' or '-': ids name folders on the nodes and appear in the script.
void validate_run_id(const std::string& id);

// `text` as one shell word: in single quotes, each ' written as '\''.
std::string shell_quote(std::string_view text);

// The whole script. Throws core::InputError for bad options or an empty job.
std::string slurm_array_script(const SlurmArrayJob& job);

// Name of the exit-status file a finished task leaves in its staging folder.
inline constexpr const char* kExitFile = "exit.txt";

}  // namespace cfddem::campaign
