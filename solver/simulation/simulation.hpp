#pragma once
// One simulation of a scene into a results folder (`cfddem run`): resolved_scene.json first,
// series.csv as it goes, VTK snapshots and checkpoint.bin at the scene's cadence, summary.json
// last (written whole, so its presence marks a finished run for the study runner).
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "solver/coupling/coupled_solver.hpp"
#include "solver/scene/scene.hpp"

namespace cfddem::simulation {

struct Progress {
  double simulated;      // s
  double duration;       // s
  double wall;           // s since the start, earlier segments of a restarted run included
  long steps;
  int simple_iterations;  // of the last step
  // Where this process began: 0 and 0, or the checkpoint's time and wall time after --restart, so
  // that the rate and the ETA are this segment's and not diluted by the earlier ones.
  double simulated_at_start = 0.0;  // s
  double wall_at_start = 0.0;       // s
};

struct RunSettings {
  std::filesystem::path out;
  int threads = 0;  // 0: the OpenMP default
  // Continue from out/checkpoint.bin (written every output.checkpoint_every of simulated time,
  // removed when the run finishes) instead of starting at t = 0.
  bool restart = false;
  // Start from the state another run left (its state.bin, or a checkpoint) instead of the scene's
  // initial bed: same particles and grid, any other setting (a SIMPLE tolerance, a drag law), and
  // the run goes on from that state's time to the scene's duration.
  std::filesystem::path from_state;
  // Write out/state.bin (the final state, as a checkpoint) when the run ends, to be continued
  // later with from_state.
  bool keep_state = false;
  std::function<void(const Progress&)> progress;
  std::function<void(const std::string&)> notice;  // one-line messages to the user (a restart)
  // Extend the finished run in `out` from its out/state.bin to the scene's longer duration: the scene
  // may differ from the run's only in time.duration and statistics.window (no earlier start than
  // the run's window, and holding no time the run kept no rows for); series.csv grows, summary.json
  // is written anew over the window, and state.bin moves to the new end.
  bool extend = false;
};

// The coupled solver of a scene at t = 0 (its initial bed, grid, gas and coupling).
std::unique_ptr<coupling::CoupledSolver> make_solver(const scene::Scene& scene, int threads);

// A run that went wrong after its first step (non-finite values, SIMPLE blowing up, the Courant
// guard, a particle leaving the grid): the message names the fluid step, the time, and what the
// failing part reported (field, cell or particle, value). The results so far and the last
// checkpoint stay in the run folder.
class RunDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Returns the summary it wrote. Throws core::InputError for bad input found before the
// first step (and for a first step above the Courant guard), and RunDiverged when a step fails.
nlohmann::json run_scene(const scene::Scene& scene, const RunSettings& settings);

}  // namespace cfddem::simulation
