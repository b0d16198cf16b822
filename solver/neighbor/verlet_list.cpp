#include "solver/neighbor/verlet_list.hpp"

#include <omp.h>

#include <algorithm>

namespace cfddem::neighbor {

VerletList::VerletList(const Bounds& bounds, Real skin, Real max_radius, long particle_count)
    : skin_(skin), cells_(bounds, 2.0 * max_radius + skin, std::max(4096L, 8 * particle_count)) {}

void VerletList::gather_partners(int i, const std::vector<Vec3>& x, const std::vector<Real>& r,
                                 std::vector<int>& out) const {
  const auto& n = cells_.counts();
  const int c = cells_.particle_cell()[i];
  const int cx = c % n[0], cy = (c / n[0]) % n[1], cz = c / (n[0] * n[1]);
  const auto& start = cells_.cell_start();
  const auto& members = cells_.cell_members();
  const std::size_t begin = out.size();
  for (int dz = std::max(cz - 1, 0); dz <= std::min(cz + 1, n[2] - 1); ++dz)
    for (int dy = std::max(cy - 1, 0); dy <= std::min(cy + 1, n[1] - 1); ++dy)
      for (int dx = std::max(cx - 1, 0); dx <= std::min(cx + 1, n[0] - 1); ++dx) {
        const int cell = dx + n[0] * (dy + n[1] * dz);
        for (int k = start[cell]; k < start[cell + 1]; ++k) {
          const int j = members[k];
          if (j <= i) continue;
          const Real reach = r[i] + r[j] + skin_;
          if ((x[j] - x[i]).squaredNorm() < reach * reach) out.push_back(j);
        }
      }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(begin), out.end());
}

void VerletList::build(const std::vector<Vec3>& positions, const std::vector<Real>& radii) {
  const int n = static_cast<int>(positions.size());
  cells_.bin(positions);
  const int threads = omp_get_max_threads();
  thread_partners_.resize(threads);
  first_.assign(static_cast<std::size_t>(n) + 1, 0);
  // Each thread lists a contiguous block of i; blocks are joined in order, so the result does not
  // depend on the thread count.
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int lo = static_cast<int>(static_cast<long>(n) * t / nt), hi = static_cast<int>(static_cast<long>(n) * (t + 1) / nt);
    auto& mine = thread_partners_[t];
    mine.clear();
    for (int i = lo; i < hi; ++i) {
      const std::size_t before = mine.size();
      gather_partners(i, positions, radii, mine);
      first_[i + 1] = static_cast<int>(mine.size() - before);
    }
#pragma omp barrier
#pragma omp single
    {
      for (int i = 0; i < n; ++i) first_[i + 1] += first_[i];
      partners_.resize(static_cast<std::size_t>(first_[n]));
    }
    if (!mine.empty()) std::copy(mine.begin(), mine.end(), partners_.begin() + first_[lo]);
  }
  build_positions_ = positions;
  ++builds_;
}

void VerletList::spatial_order(const std::vector<Vec3>& positions, std::vector<int>& order) {
  cells_.bin(positions);
  order.assign(cells_.cell_members().begin(), cells_.cell_members().end());
}

bool moved_beyond(const std::vector<Vec3>& positions, const std::vector<Vec3>& reference, Real distance) {
  if (positions.size() != reference.size()) return true;
  const Real limit2 = distance * distance;
  for (std::size_t i = 0; i < positions.size(); ++i)
    if ((positions[i] - reference[i]).squaredNorm() > limit2) return true;
  return false;
}

bool VerletList::needs_rebuild(const std::vector<Vec3>& positions) const {
  return builds_ == 0 || moved_beyond(positions, build_positions_, trigger_distance());
}

void VerletList::restore(const std::vector<Vec3>& build_positions, const std::vector<Real>& radii, long builds) {
  build(build_positions, radii);
  builds_ = builds;
}

}  // namespace cfddem::neighbor
