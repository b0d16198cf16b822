#pragma once
// Time-averaged fields over the statistics window, cell by cell, as OpenFOAM's fieldAverage
// function object keeps them (running sums of the field and its square per sample): mean and
// variance of the void fraction, the pressure and each gas velocity component; and of the
// particles binned into the cell holding their centre, the solids-volume-weighted mean and variance
// of each velocity component (sum over samples and particles of V v and V v^2 over the sum of V)
// and the mean solids flux (sum of V v over the cell volume, m/s). Reads state, never writes it.
#include <cstdint>
#include <vector>

#include "solver/core/state_archive.hpp"
#include "solver/core/types.hpp"
#include "solver/grid/structured_grid.hpp"
#include "solver/probes/binned_solids.hpp"

namespace cfddem::probes {

using core::Real;
using core::Vec3;

struct GasSample {
  const std::vector<Real>& void_fraction;
  const std::vector<Real>& pressure;
  const std::vector<Vec3>& velocity;  // cell centred
};

// Per cell, x-fastest as the grid orders them.
struct AveragedFields {
  std::uint64_t samples = 0;
  std::vector<Real> void_fraction_mean, void_fraction_variance;
  std::vector<Real> pressure_mean, pressure_variance;
  std::vector<Vec3> gas_velocity_mean, gas_velocity_variance;
  // Zero where no particle centre was ever in the cell (solids_volume_fraction 0 tells those apart).
  std::vector<Vec3> particle_velocity_mean, particle_velocity_variance;
  std::vector<Vec3> solids_flux_mean;         // m/s: times rho_p for kg/(m2 s)
  std::vector<Real> solids_volume_fraction;   // mean binned solids volume over the cell volume
};

class FieldAverage {
 public:
  explicit FieldAverage(const grid::StructuredGrid& grid);
  void add(const GasSample& gas, const BinnedSolids& solids);
  void add(const GasSample& gas, const ParticleSample& particles);  // bins them first
  std::uint64_t samples() const noexcept { return samples_; }
  AveragedFields result() const;
  void save_state(core::StateWriter& out) const;
  void load_state(core::StateReader& in);

 private:
  const grid::StructuredGrid& grid_;
  std::uint64_t samples_ = 0;
  std::vector<Real> eps_, eps2_, p_, p2_, solids_volume_;
  std::vector<Vec3> u_, u2_, volume_v_, volume_v2_;
};

}  // namespace cfddem::probes
