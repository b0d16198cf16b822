#include "solver/gas/parallel_loop.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace cfddem::gas {

int available_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

ThreadsScope::ThreadsScope(int threads) {
#ifdef _OPENMP
  if (threads > 0) {
    previous_ = omp_get_max_threads();
    omp_set_num_threads(threads);
  }
#else
  (void)threads;
#endif
}

ThreadsScope::~ThreadsScope() {
#ifdef _OPENMP
  if (previous_ > 0) omp_set_num_threads(previous_);
#endif
}

}  // namespace cfddem::gas
