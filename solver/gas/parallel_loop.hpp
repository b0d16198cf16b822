#pragma once
// Loops over grid nodes fork OpenMP threads only when there is enough work to amortise the
// fork and barrier (a few microseconds each, far more on a loaded machine); small grids, such as
// the verification cases, run serially.
namespace cfddem::gas {

inline constexpr long kParallelMinimumNodes = 16384;
// Loops that do about 100 ns of work per node or more (the SIMPLE face and cell loops of
// pressure_correction.hpp) pay for a fork (about 13 us with passive waiting here) from this size.
inline constexpr long kParallelMinimumHeavyNodes = 2048;

// Threads an OpenMP region started here would get (1 without OpenMP).
int available_threads();

// Within its scope, OpenMP regions started by the calling thread (including Eigen's threaded
// sparse products, which fork from 20,000 non-zeros on) use one thread when `serial`.
// omp_set_num_threads changes only the calling thread's setting, so other threads are untouched.
class SerialScope {
 public:
  explicit SerialScope(bool serial);
  ~SerialScope();
  SerialScope(const SerialScope&) = delete;
  SerialScope& operator=(const SerialScope&) = delete;

 private:
  int previous_ = 0;
};

}  // namespace cfddem::gas
