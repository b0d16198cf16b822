#pragma once
// Maps particles onto the grid with a chosen method, in parallel, into CellWeights.
// The mapper owns one WeightBuffer per thread and keeps their capacity between calls,
// so repeated calls (one per fluid step) do not allocate in the per-particle loop.
#include <vector>

#include "solver/grid/structured_grid.hpp"
#include "solver/void_fraction/cell_weights.hpp"
#include "solver/void_fraction/method.hpp"
#include "solver/void_fraction/particle_set.hpp"
#include "solver/void_fraction/weight_buffer.hpp"

namespace cfddem::void_fraction {

class ParticleMapper {
 public:
  // threads <= 0: the OpenMP default.
  explicit ParticleMapper(int threads = 0) : threads_(threads) {}

  // Validates the particles (validate_particles) and fills `out`.
  void map(const Method& method, const grid::StructuredGrid& grid, const ParticleSet& particles, CellWeights& out);

 private:
  template <class TypedMethod>
  void map_typed(const TypedMethod& method, const grid::StructuredGrid& grid, const ParticleSet& particles,
                 CellWeights& out);
  void gather(const ParticleSet& particles, int threads, CellWeights& out);

  int threads_;
  std::vector<WeightBuffer> buffers_;
};

}  // namespace cfddem::void_fraction
