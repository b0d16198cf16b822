#pragma once
// Half Verlet list (each pair once, i < j) over spheres: a pair is listed when its gap is below the
// skin, |x_i - x_j| < r_i + r_j + skin. The list stays valid until some particle has moved more than
// skin/2 since the build (two particles closing in then still cannot reach contact unlisted), so the
// caller rebuilds on that displacement trigger only (Verlet 1967; Allen & Tildesley, ch. 5).
#include <vector>

#include "solver/neighbor/cell_list.hpp"

namespace cfddem::neighbor {

// True when some position lies more than `distance` from its reference (or the sizes differ): the
// displacement trigger of a list built at `reference`.
bool moved_beyond(const std::vector<Vec3>& positions, const std::vector<Vec3>& reference, Real distance);

class VerletList {
 public:
  // particle_count sizes the cell index (at most 8 cells per particle, at least 4096 cells).
  VerletList(const Bounds& bounds, Real skin, Real max_radius, long particle_count = 0);

  // Rebuilds from a cell list; positions at the build are kept for the displacement trigger.
  // Partners of i are in increasing index order, so the list is the same for any thread count.
  void build(const std::vector<Vec3>& positions, const std::vector<Real>& radii);
  // A restart: the list of a checkpoint, rebuilt from the positions of its last build (the same
  // pairs in the same order), with that build count, so the rebuild and sort cadence continue.
  void restore(const std::vector<Vec3>& build_positions, const std::vector<Real>& radii, long builds);

  // True when some particle moved more than skin/2 since the last build (or none was done).
  bool needs_rebuild(const std::vector<Vec3>& positions) const;
  Real trigger_distance() const noexcept { return 0.5 * skin_; }
  const std::vector<Vec3>& build_positions() const noexcept { return build_positions_; }

  // Particle indices cell by cell (x fastest, then y, then z): an order in which neighbours in space
  // are neighbours in memory. Particles are not moved; the caller permutes its arrays with it.
  void spatial_order(const std::vector<Vec3>& positions, std::vector<int>& order);

  Real skin() const noexcept { return skin_; }
  // Partners of i: partners()[first()[i] .. first()[i+1]).
  const std::vector<int>& first() const noexcept { return first_; }
  const std::vector<int>& partners() const noexcept { return partners_; }
  std::size_t pair_count() const noexcept { return partners_.size(); }
  long builds() const noexcept { return builds_; }
  const CellList& cells() const noexcept { return cells_; }

 private:
  void gather_partners(int i, const std::vector<Vec3>& x, const std::vector<Real>& r, std::vector<int>& out) const;

  Real skin_;
  CellList cells_;
  std::vector<int> first_;
  std::vector<int> partners_;
  std::vector<std::vector<int>> thread_partners_;
  std::vector<Vec3> build_positions_;
  long builds_ = 0;
};

}  // namespace cfddem::neighbor
