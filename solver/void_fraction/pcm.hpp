#pragma once
// Particle centroid method (PCM, seed "conventional"): the whole particle volume goes
// to the cell holding its centre. A centre outside the box (a particle crossing a wall)
// goes to the nearest cell, so PCM never reports volume outside the domain.
#include <cstddef>

#include "solver/void_fraction/cell_locator.hpp"
#include "solver/void_fraction/sphere_box_overlap.hpp"
#include "solver/void_fraction/weight_buffer.hpp"

namespace cfddem::void_fraction {

struct Pcm {
  static constexpr const char* name = "pcm";

  void map(const CellLocator& at, const Vec3& centre, Real radius, WeightBuffer& out) const {
    const std::size_t first = out.cells.size();
    out.add(at.holding_cell(centre), sphere_volume(radius));
    out.finish_particle(first, 0);
  }
};

}  // namespace cfddem::void_fraction
