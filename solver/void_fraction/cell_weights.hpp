#pragma once
// The particle-to-cell map every void-fraction method produces (CSR layout): for
// particle p, entries [offsets[p], offsets[p+1]) list the cells it touches with the
// volume of the particle inside each. The weight w_ic = volume / V_p is the fraction
// the coupling uses both for the void fraction and for the momentum returned to the
// gas (seed "weighted by the particle fractional volume"), so both stay consistent.
#include <cstddef>
#include <vector>

#include "solver/core/types.hpp"

namespace cfddem::void_fraction {

struct CellWeights {
  std::vector<std::size_t> offsets{0};  // size particles + 1
  std::vector<std::size_t> cells;       // linear cell index (grid::StructuredGrid::linear)
  std::vector<core::Real> volumes;      // particle volume inside that cell [m^3]
  std::vector<core::Real> particle_volumes;  // V_p of each particle
  std::vector<core::Real> outside_volumes;   // part of each particle outside the domain (no cell)

  std::size_t particle_count() const noexcept { return offsets.size() - 1; }
  std::size_t begin(std::size_t p) const noexcept { return offsets[p]; }
  std::size_t end(std::size_t p) const noexcept { return offsets[p + 1]; }
  // Fraction of particle p's volume held by entry e.
  core::Real weight(std::size_t p, std::size_t e) const noexcept { return volumes[e] / particle_volumes[p]; }
  void clear();
};

}  // namespace cfddem::void_fraction
