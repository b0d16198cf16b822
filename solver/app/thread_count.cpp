#include "solver/app/thread_count.hpp"

#include <omp.h>

#include <cstdlib>
#include <string>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::app {

int thread_count(int requested, long particles) {
  const int processors = omp_get_num_procs();
  if (requested < 0) throw core::InputError("--threads", std::to_string(requested), "must be >= 0 (0: chosen from the scene)");
  if (requested > kThreadsPerProcessor * processors)
    throw core::InputError("--threads", std::to_string(requested),
                           fmt::format("must be at most {} ({} per processor this process may use)",
                                       kThreadsPerProcessor * processors, kThreadsPerProcessor));
  if (requested > 0) return requested;
  if (const char* env = std::getenv("OMP_NUM_THREADS"); env && *env) return omp_get_max_threads();
  return particles >= 0 && particles < kParallelFromParticles ? 1 : processors;
}

}  // namespace cfddem::app
