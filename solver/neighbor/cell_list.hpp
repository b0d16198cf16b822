#pragma once
// Particles binned into cubic-ish cells no smaller than the largest interaction range, so every
// partner of a particle lies in its own cell or one of the 26 around it (Allen & Tildesley, ch. 5).
#include <array>
#include <vector>

#include "solver/core/types.hpp"

namespace cfddem::neighbor {

using core::Real;
using core::Vec3;

struct Bounds {
  Vec3 lo;
  Vec3 hi;
};

class CellList {
 public:
  // Cells of edge >= min_edge covering `bounds`, at most max_cells of them (a sparse system in a big
  // box gets larger cells instead of a huge empty index); positions outside go to the edge cells.
  CellList(const Bounds& bounds, Real min_edge, long max_cells = 1L << 22);

  // Bins all positions: members of cell c are cell_members()[cell_start()[c] .. cell_start()[c+1]).
  void bin(const std::vector<Vec3>& positions);

  int cell_of(const Vec3& p) const;
  const std::array<int, 3>& counts() const noexcept { return counts_; }
  int cell_count() const noexcept { return counts_[0] * counts_[1] * counts_[2]; }
  const std::vector<int>& cell_start() const noexcept { return start_; }
  const std::vector<int>& cell_members() const noexcept { return members_; }
  // Cell of each particle after the last bin().
  const std::vector<int>& particle_cell() const noexcept { return particle_cell_; }

 private:
  Bounds bounds_;
  std::array<int, 3> counts_{};
  Vec3 inverse_edge_;
  std::vector<int> start_;
  std::vector<int> members_;
  std::vector<int> particle_cell_;
  std::vector<int> fill_;
};

}  // namespace cfddem::neighbor
