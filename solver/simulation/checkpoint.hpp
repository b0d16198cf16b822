#pragma once
// checkpoint.bin of a run folder: the whole state of a run at the end of a fluid step (solver,
// probe window, counters, the length series.csv had), written atomically, so a run killed at any
// moment restarts from its last checkpoint (`cfddem run --restart`) and then writes what the
// uninterrupted run would have written, bit for bit on any thread count.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "solver/core/state_archive.hpp"
#include "solver/coupling/coupled_solver.hpp"
#include "solver/simulation/probe_recorder.hpp"

namespace cfddem::simulation {

inline constexpr const char* kCheckpointFile = "checkpoint.bin";
inline constexpr const char* kStateFile = "state.bin";  // a finished run's final state, on request

// Where the run loop stands at a checkpoint.
struct RunCounters {
  long step = 0;         // fluid steps done
  long iterations = 0;   // SIMPLE iterations so far
  long unconverged = 0;  // steps that ended at max_iterations
  double wall = 0;       // wall seconds spent so far, all sessions of the run
  std::uintmax_t series_bytes = 0;
  double time = 0;       // simulated, s (for messages)
  long step_offset = 0;  // fluid steps before this run began (a run started from another's state)
};

void write_checkpoint(const std::filesystem::path& file, const std::string& scene_text, const RunCounters& counters,
                      const coupling::CoupledSolver& solver, const ProbeRecorder& recorder);

// A checkpoint being read: its counters first, then the states in the order they were written.
class CheckpointReader {
 public:
  // Throws core::InputError when the file is missing, damaged, or was written for another scene
  // (naming the first scene value that differs).
  CheckpointReader(const std::filesystem::path& file, const std::string& scene_text);
  // A state to start another run from (`cfddem run --from-state`): any scene; what must match (the
  // particle count, the grid) is checked as the solver loads it.
  explicit CheckpointReader(const std::filesystem::path& file);
  // A finished run's state to extend (`cfddem extend`): the scene may differ from the saved one only
  // at the JSON pointers `may_differ` (and below them); anything else is refused by name.
  CheckpointReader(const std::filesystem::path& file, const std::string& scene_text,
                   const std::vector<std::string>& may_differ);
  const RunCounters& counters() const noexcept { return counters_; }
  const std::string& saved_scene() const noexcept { return saved_scene_; }
  // Loads the solver and the recorder; throws core::InputError if anything is left over or missing.
  void load(coupling::CoupledSolver& solver, ProbeRecorder& recorder);
  // Loads the solver only: the saved probe window belongs to the run that wrote it.
  void load_solver(coupling::CoupledSolver& solver);
  // Loads the time and the particles only (CoupledSolver::load_particles): any grid of the bed.
  void load_particles(coupling::CoupledSolver& solver);

 private:
  core::StateReader in_;
  std::string saved_scene_;
  RunCounters counters_;
};

}  // namespace cfddem::simulation
