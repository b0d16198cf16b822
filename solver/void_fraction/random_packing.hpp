#pragma once
// A random dense packing of equal spheres in a box, for benchmarks and tests that need
// a bed without running DEM: centres drawn uniformly in the region, then overlaps removed
// by repeated pairwise push-apart sweeps (Jodrey-Tory style relaxation) with a cell list,
// until the largest overlap is below the tolerance. Deterministic for a given seed.
// It is not a DEM-settled bed: it has no gravity, no contact network, no wall ordering.
#include <cstdint>
#include <vector>

#include "solver/grid/structured_grid.hpp"

namespace cfddem::void_fraction {

struct PackingSpec {
  grid::Box region;          // the box the spheres must lie in (walls included)
  core::Real radius = 0;
  std::size_t count = 0;
  std::uint64_t seed = 1;
  core::Real overlap_tolerance = 1e-3;  // largest overlap allowed, relative to the diameter
  int max_sweeps = 5000;
};

struct Packing {
  std::vector<core::Vec3> centres;
  core::Real solid_fraction = 0;  // sphere volume / region volume
  core::Real max_overlap = 0;     // largest pair overlap reached, relative to the diameter
  int sweeps = 0;
  bool converged = false;
};

// Throws core::InputError naming "packing.radius" or "packing.count" for a non-positive
// radius or a solid fraction that no packing reaches (above 0.64, random close packing).
Packing random_packing(const PackingSpec& spec);

}  // namespace cfddem::void_fraction
