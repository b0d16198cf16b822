#pragma once
// Exact ("analytical") method, seed Table 1 generalised: the volume of the sphere in
// each cell it touches, in closed form, for any cell-to-particle size ratio. Per axis
// the faces crossing the particle are listed once (offsets t_0 < ... < t_m from the
// centre, clipped to [-r, r] and to the domain walls); the orthant volumes
// V(x > t_i, y > t_j, z > t_k) are evaluated once per face triple and each cell's
// volume is their 8-term difference, so neighbouring cells share the work and the
// pieces telescope to the particle volume. The part beyond a wall belongs to no cell.
#include "solver/void_fraction/cell_locator.hpp"
#include "solver/void_fraction/weight_buffer.hpp"

namespace cfddem::void_fraction {

struct ExactOverlap {
  static constexpr const char* name = "exact";

  void map(const CellLocator& at, const core::Vec3& centre, core::Real radius, WeightBuffer& out) const;
};

}  // namespace cfddem::void_fraction
