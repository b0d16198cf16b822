#pragma once
// A read-only view of the particles a void-fraction method maps onto the grid
// (structure of arrays, as the DEM stores them).
#include <cstddef>
#include <vector>

#include "solver/core/types.hpp"
#include "solver/grid/structured_grid.hpp"

namespace cfddem::void_fraction {

struct ParticleSet {
  const std::vector<core::Vec3>& centres;
  const std::vector<core::Real>& radii;
  std::size_t size() const noexcept { return centres.size(); }
};

// Throws core::InputError naming "particles[i].radius" (non-positive or non-finite),
// "particles[i].centre" (non-finite), "particles[i]" (no volume inside the grid's box)
// or "particles.radii" (count differs from the centres).
void validate_particles(const grid::StructuredGrid& grid, const ParticleSet& particles);

}  // namespace cfddem::void_fraction
