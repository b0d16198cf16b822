#pragma once
// Loops over grid nodes fork OpenMP threads only when there is enough work to amortise the
// fork and barrier (a few microseconds each, far more on a loaded machine); small grids, such as
// the verification cases, run serially.
#include <utility>
#include <vector>

namespace cfddem::gas {

inline constexpr long kParallelMinimumNodes = 16384;
// Loops that do about 100 ns of work per node or more (the SIMPLE face and cell loops of
// pressure_correction.hpp) pay for a fork (about 13 us with passive waiting here) from this size.
inline constexpr long kParallelMinimumHeavyNodes = 2048;

// Threads an OpenMP region started here would get (1 without OpenMP).
int available_threads();

// Two sums over a grid that come out the same bytes for any thread count: each z layer is summed by
// one thread in a fixed order (set), and the layers are added in order (total). An OpenMP
// reduction would add the threads' partial sums, which round differently for each split.
class LayerSums {
 public:
  explicit LayerSums(int layers) : first_(static_cast<std::size_t>(layers)), second_(static_cast<std::size_t>(layers)) {}
  void set(int layer, double first, double second) {
    first_[static_cast<std::size_t>(layer)] = first;
    second_[static_cast<std::size_t>(layer)] = second;
  }
  std::pair<double, double> total() const {
    double a = 0, b = 0;
    for (std::size_t k = 0; k < first_.size(); ++k) {
      a += first_[k];
      b += second_[k];
    }
    return {a, b};
  }

 private:
  std::vector<double> first_, second_;
};

// Within its scope, OpenMP regions started by the calling thread (including Eigen's threaded
// sparse products, which fork from 20,000 non-zeros on) use `threads` threads; threads < 1 changes
// nothing. omp_set_num_threads changes only the calling thread's setting, so other threads are
// untouched.
class ThreadsScope {
 public:
  explicit ThreadsScope(int threads);
  ~ThreadsScope();
  ThreadsScope(const ThreadsScope&) = delete;
  ThreadsScope& operator=(const ThreadsScope&) = delete;

 private:
  int previous_ = 0;
};

// One thread within its scope when `serial`.
class SerialScope : public ThreadsScope {
 public:
  explicit SerialScope(bool serial) : ThreadsScope(serial ? 1 : 0) {}
};

}  // namespace cfddem::gas
