#pragma once
// Confidence intervals of the time averages at every probe-line and probe-plane point: each
// sample (a series.csv row in the statistics window) is interpolated at the points as the averages
// are (trilinear between cell centres) and kept as batch means (solver/probes/batch_means.hpp):
// the void fraction, the pressure, the gas velocity, and of the binned particles the solids volume
// fraction phi and the solids flux F (sum of V v over the cell volume). The particle velocity at a
// point is mean(F) / mean(phi), a ratio of means; its interval and the particle speed's
// |mean(F) / mean(phi)| are the delta method's: the batch means of
//   z = (dv/dF) F + (dv/dphi) phi,  with dv_i/dF_i = 1 / phi,  dv_i/dphi = -v_i / phi,
// and for the speed the same projected on v / |v|. Reads state, never writes it.
#include <vector>

#include "solver/core/state_archive.hpp"
#include "solver/grid/structured_grid.hpp"
#include "solver/probes/batch_means.hpp"
#include "solver/probes/binned_solids.hpp"
#include "solver/scene/scene.hpp"

namespace cfddem::simulation {

// Half-widths of the 95 % intervals of one point's means (NaN while fewer than two batches are
// complete, or for the particles where no particle was ever binned near the point).
struct PointInterval {
  core::Real void_fraction, pressure;
  core::Vec3 gas_velocity, particle_velocity;
  core::Real particle_speed_mean, particle_speed;  // |mean particle velocity| and its half-width
};

class ProbePointIntervals {
 public:
  static constexpr core::Real kLevel = 0.95;
  // The points of every scene line, then of every plane, in their CSV order.
  explicit ProbePointIntervals(const scene::Probes& probes);
  std::size_t points() const noexcept { return points_.size(); }

  void add(const grid::StructuredGrid& grid, const std::vector<core::Real>& void_fraction,
           const std::vector<core::Real>& pressure, const std::vector<core::Vec3>& gas_velocity,
           const probes::BinnedSolids& solids);
  PointInterval at(std::size_t point) const;
  int batches() const noexcept { return batches_.complete_batches(); }
  std::uint64_t batch_samples() const noexcept { return batches_.batch_size(); }

  void save_state(core::StateWriter& out) const { batches_.save_state(out); }
  void load_state(core::StateReader& in) { batches_.load_state(in); }

 private:
  std::vector<core::Vec3> points_;
  probes::BatchMeans batches_;
  std::vector<core::Real> sample_;  // scratch: one sample of every point's quantities
};

}  // namespace cfddem::simulation
