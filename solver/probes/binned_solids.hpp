#pragma once
// The particles of one sample binned into the cell holding their centre: per cell the solids
// volume V and the sums of V v and V v^2 (componentwise), from which the field averages
// (field_average.hpp) and the probe points' intervals take the solids-volume-weighted particle
// velocity. Reads state, never writes it.
#include <vector>

#include "solver/core/types.hpp"
#include "solver/grid/structured_grid.hpp"

namespace cfddem::probes {

using core::Real;
using core::Vec3;

struct ParticleSample {
  const std::vector<Vec3>& position;
  const std::vector<Vec3>& velocity;
  const std::vector<Real>& radius;
};

struct BinnedSolids {
  std::vector<Real> volume;
  std::vector<Vec3> volume_velocity, volume_velocity_squared;
};

// Overwrites `out` (its buffers reused); particles outside the grid are not binned.
void bin_solids(const grid::StructuredGrid& grid, const ParticleSample& particles, BinnedSolids& out);

}  // namespace cfddem::probes
