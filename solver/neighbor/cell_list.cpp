#include "solver/neighbor/cell_list.hpp"

#include <algorithm>
#include <cmath>

namespace cfddem::neighbor {

CellList::CellList(const Bounds& bounds, Real min_edge, long max_cells) : bounds_(bounds) {
  Real edge = min_edge;
  for (;;) {
    long total = 1;
    for (int a = 0; a < 3; ++a) {
      const Real length = bounds.hi[a] - bounds.lo[a];
      counts_[a] = std::max(1, static_cast<int>(std::min(1e6, std::floor(length / edge))));
      inverse_edge_[a] = counts_[a] / length;
      total *= counts_[a];
    }
    if (total <= std::max(1L, max_cells)) break;
    edge *= 1.25;
  }
  start_.assign(static_cast<std::size_t>(cell_count()) + 1, 0);
}

int CellList::cell_of(const Vec3& p) const {
  int index[3];
  for (int a = 0; a < 3; ++a) {
    const int i = static_cast<int>(std::floor((p[a] - bounds_.lo[a]) * inverse_edge_[a]));
    index[a] = std::clamp(i, 0, counts_[a] - 1);
  }
  return index[0] + counts_[0] * (index[1] + counts_[1] * index[2]);
}

void CellList::bin(const std::vector<Vec3>& positions) {
  const std::size_t n = positions.size();
  particle_cell_.resize(n);
  members_.resize(n);
  std::fill(start_.begin(), start_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    particle_cell_[i] = cell_of(positions[i]);
    ++start_[particle_cell_[i] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  // Counting sort, stable: members of a cell stay in increasing particle order (deterministic lists).
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) members_[fill_[particle_cell_[i]]++] = static_cast<int>(i);
}

}  // namespace cfddem::neighbor
