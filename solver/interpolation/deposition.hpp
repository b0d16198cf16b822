#pragma once
// Particle quantities to cells with the void-fraction weights w_ic = V_ic / V_p, so the
// momentum a particle returns to the gas is split exactly as its volume was (seed
// "weighted by the particle fractional volume"). The part of a wall-crossing particle
// outside the domain belongs to no cell: `InsideShare` renormalises over the inside part
// so nothing is lost (conserves the deposited total, e.g. momentum exchange);
// `VolumeShare` deposits only the inside fraction (what a volume field needs).
#include <vector>

#include "solver/void_fraction/cell_weights.hpp"

namespace cfddem::interpolation {

enum class Share { InsideShare, VolumeShare };

// cell_sums[c] += sum_p w_pc q_p for every particle p (cell_sums must hold one entry per cell).
template <class T>
void deposit(const void_fraction::CellWeights& w, const std::vector<T>& per_particle, Share share,
             std::vector<T>& cell_sums) {
  for (std::size_t p = 0; p < w.particle_count(); ++p) {
    const core::Real held = w.particle_volumes[p] - w.outside_volumes[p];
    const core::Real scale = share == Share::InsideShare && held > 0 ? 1 / held : 1 / w.particle_volumes[p];
    for (std::size_t e = w.begin(p); e < w.end(p); ++e) cell_sums[w.cells[e]] += (w.volumes[e] * scale) * per_particle[p];
  }
}

}  // namespace cfddem::interpolation
