#pragma once
// Running another program (the SLURM clients sbatch, squeue, sacct, scancel, and `cfddem check`): argv
// straight to the program, found on PATH, never through a shell.
#include <string>
#include <vector>

namespace cfddem::campaign {

struct CommandOutput {
  bool started;    // false: the program was not found or could not be run
  int exit_code;   // 128 + signal when killed
  std::string out;
  std::string err;
};

// Runs argv[0] (searched on PATH) with stdin from /dev/null and waits for it.
CommandOutput run_external(const std::vector<std::string>& argv);

}  // namespace cfddem::campaign
