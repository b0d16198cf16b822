#pragma once
// One coupled run as `cfddem run` and `cfddem extend` start it: the thread count chosen, progress
// on stderr, and bad input found once the run has begun leaving nothing behind (OutputGuard).
#include <nlohmann/json.hpp>

#include "solver/scene/scene.hpp"
#include "solver/simulation/simulation.hpp"

namespace cfddem::app {

// `settings.out`, restart, from_state, keep_state and extend as the command wants them; threads,
// progress and notice are set here from `requested_threads` (0: chosen from the scene).
nlohmann::json guarded_run(const scene::Scene& scene, simulation::RunSettings settings, int requested_threads);

}  // namespace cfddem::app
