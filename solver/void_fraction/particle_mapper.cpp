#include "solver/void_fraction/particle_mapper.hpp"

#include <algorithm>
#include <cstring>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace cfddem::void_fraction {

namespace {

int resolve_threads(int requested) {
#ifdef _OPENMP
  return requested > 0 ? requested : omp_get_max_threads();
#else
  (void)requested;
  return 1;
#endif
}

int this_thread() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

}  // namespace

void ParticleMapper::map(const Method& method, const grid::StructuredGrid& grid, const ParticleSet& particles,
                         CellWeights& out) {
  validate_particles(grid, particles);
  std::visit([&](const auto& typed) { map_typed(typed, grid, particles, out); }, method);
}

template <class TypedMethod>
void ParticleMapper::map_typed(const TypedMethod& method, const grid::StructuredGrid& grid,
                               const ParticleSet& particles, CellWeights& out) {
  const int threads = resolve_threads(threads_);
  if (buffers_.size() < static_cast<std::size_t>(threads)) buffers_.resize(threads);
  const std::size_t n = particles.size();
#pragma omp parallel num_threads(threads)
  {
    const int t = this_thread();
    WeightBuffer& buffer = buffers_[t];
    buffer.clear();
    const std::size_t begin = n * t / threads, end = n * (t + 1) / threads;
    const CellLocator at(grid);
    for (std::size_t p = begin; p < end; ++p) method.map(at, particles.centres[p], particles.radii[p], buffer);
  }
  gather(particles, threads, out);
}

// Concatenates the per-thread buffers (each holds a contiguous block of particles).
void ParticleMapper::gather(const ParticleSet& particles, int threads, CellWeights& out) {
  const std::size_t n = particles.size();
  out.offsets.resize(n + 1);
  out.particle_volumes.resize(n);
  out.outside_volumes.resize(n);
  std::size_t total = 0;  // entries so far
  std::size_t p = 0;
  out.offsets[0] = 0;
  for (int t = 0; t < threads; ++t) {
    const WeightBuffer& b = buffers_[t];
    for (std::size_t i = 0; i < b.counts.size(); ++i, ++p) {
      total += b.counts[i];
      out.offsets[p + 1] = total;
      out.outside_volumes[p] = b.outside[i];
      out.particle_volumes[p] = sphere_volume(particles.radii[p]);
    }
  }
  // The first block is swapped in rather than copied (the buffer takes over the old
  // arrays' capacity for the next call); the others are appended.
  std::swap(out.cells, buffers_[0].cells);
  std::swap(out.volumes, buffers_[0].volumes);
  for (int t = 1; t < threads; ++t) {
    const WeightBuffer& b = buffers_[t];
    out.cells.insert(out.cells.end(), b.cells.begin(), b.cells.end());
    out.volumes.insert(out.volumes.end(), b.volumes.begin(), b.volumes.end());
  }
}

}  // namespace cfddem::void_fraction
