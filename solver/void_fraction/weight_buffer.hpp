#pragma once
// Per-thread output of a method: entries of consecutive particles, appended without
// allocation once the capacity has grown (the buffers live as long as the mapper).
#include <cstddef>
#include <vector>

#include "solver/core/types.hpp"

namespace cfddem::void_fraction {

// One cache line or more to itself: the mapper keeps one buffer per thread side by side, and each
// append writes its vectors' ends, so two buffers sharing a line would make the threads take turns
// with it on every particle (false sharing).
struct alignas(64) WeightBuffer {
  std::vector<std::size_t> counts;  // entries per particle
  std::vector<std::size_t> cells;
  std::vector<core::Real> volumes;
  std::vector<core::Real> outside;
  std::vector<core::Real> scratch;  // method workspace (exact: face offsets, corner table)

  void add(std::size_t cell, core::Real volume) {
    cells.push_back(cell);
    volumes.push_back(volume);
  }
  // Closes the current particle, which started at entry `first`.
  void finish_particle(std::size_t first, core::Real outside_volume) {
    counts.push_back(cells.size() - first);
    outside.push_back(outside_volume);
  }
  void clear() {
    counts.clear();
    cells.clear();
    volumes.clear();
    outside.clear();
  }
};

}  // namespace cfddem::void_fraction
