#include "solver/app/guarded_run.hpp"

#include <omp.h>

#include <iostream>

#include "solver/app/output_guard.hpp"
#include "solver/app/progress_printer.hpp"
#include "solver/app/thread_count.hpp"
#include "solver/core/input_error.hpp"

namespace cfddem::app {

nlohmann::json guarded_run(const scene::Scene& scene, simulation::RunSettings settings, int requested_threads) {
  settings.threads = thread_count(requested_threads, scene.initial.pour ? scene.initial.pour->count : -1);
  omp_set_num_threads(settings.threads);
  settings.progress = progress_printer();
  settings.notice = [](const std::string& line) { std::cerr << line << "\n"; };
  const OutputGuard guard(settings.out);
  try {
    return simulation::run_scene(scene, settings);
  } catch (const core::InputError&) {
    guard.undo();
    throw;
  }
}

}  // namespace cfddem::app
