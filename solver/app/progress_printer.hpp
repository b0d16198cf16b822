#pragma once
// The progress line of `cfddem run` and `cfddem extend` on stderr.
#include <functional>

#include "solver/simulation/simulation.hpp"

namespace cfddem::app {

// One line a second on a terminal, every 5 % of the run otherwise (logs stay short).
std::function<void(const simulation::Progress&)> progress_printer();

}  // namespace cfddem::app
