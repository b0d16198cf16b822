#include "solver/gas/parallel_loop.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace cfddem::gas {

SerialScope::SerialScope(bool serial) {
#ifdef _OPENMP
  if (serial) {
    previous_ = omp_get_max_threads();
    omp_set_num_threads(1);
  }
#else
  (void)serial;
#endif
}

SerialScope::~SerialScope() {
#ifdef _OPENMP
  if (previous_ > 0) omp_set_num_threads(previous_);
#endif
}

}  // namespace cfddem::gas
