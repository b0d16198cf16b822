#pragma once
// Particle centroid method (PCM, seed "conventional"): the whole particle volume goes
// to the cell holding its centre. A centre outside the box (a particle crossing a wall)
// goes to the nearest cell, so PCM never reports volume outside the domain.
#include <cstddef>

#include "solver/grid/structured_grid.hpp"
#include "solver/void_fraction/sphere_box_overlap.hpp"
#include "solver/void_fraction/weight_buffer.hpp"

namespace cfddem::void_fraction {

struct Pcm {
  static constexpr const char* name = "pcm";

  void map(const grid::StructuredGrid& g, const Vec3& centre, Real radius, WeightBuffer& out) const {
    const std::size_t first = out.cells.size();
    out.add(g.linear(g.axis_cell(0, centre[0]), g.axis_cell(1, centre[1]), g.axis_cell(2, centre[2])),
            sphere_volume(radius));
    out.finish_particle(first, 0);
  }
};

}  // namespace cfddem::void_fraction
