#include "solver/probes/field_average.hpp"

#include <algorithm>
#include <cmath>

namespace cfddem::probes {

namespace {
// The variance from running sums of x and x^2 over n samples (never below zero by rounding).
Real variance(Real sum, Real sum_of_squares, Real n) { return std::max(0.0, sum_of_squares / n - (sum / n) * (sum / n)); }
}  // namespace

FieldAverage::FieldAverage(const grid::StructuredGrid& grid)
    : grid_(grid),
      eps_(grid.cell_count(), 0.0),
      eps2_(grid.cell_count(), 0.0),
      p_(grid.cell_count(), 0.0),
      p2_(grid.cell_count(), 0.0),
      solids_volume_(grid.cell_count(), 0.0),
      u_(grid.cell_count(), Vec3::Zero()),
      u2_(grid.cell_count(), Vec3::Zero()),
      volume_v_(grid.cell_count(), Vec3::Zero()),
      volume_v2_(grid.cell_count(), Vec3::Zero()) {}

void FieldAverage::add(const GasSample& gas, const BinnedSolids& solids) {
  for (std::size_t n = 0; n < eps_.size(); ++n) {
    eps_[n] += gas.void_fraction[n];
    eps2_[n] += gas.void_fraction[n] * gas.void_fraction[n];
    p_[n] += gas.pressure[n];
    p2_[n] += gas.pressure[n] * gas.pressure[n];
    u_[n] += gas.velocity[n];
    u2_[n] += gas.velocity[n].cwiseProduct(gas.velocity[n]);
    solids_volume_[n] += solids.volume[n];
    volume_v_[n] += solids.volume_velocity[n];
    volume_v2_[n] += solids.volume_velocity_squared[n];
  }
  ++samples_;
}

void FieldAverage::add(const GasSample& gas, const ParticleSample& particles) {
  BinnedSolids solids;
  bin_solids(grid_, particles, solids);
  add(gas, solids);
}

AveragedFields FieldAverage::result() const {
  AveragedFields a;
  a.samples = samples_;
  const std::size_t cells = eps_.size();
  const Real n = static_cast<Real>(samples_);
  const Real cell_volume = grid_.cell_volume();
  a.void_fraction_mean.resize(cells);
  a.void_fraction_variance.resize(cells);
  a.pressure_mean.resize(cells);
  a.pressure_variance.resize(cells);
  a.gas_velocity_mean.resize(cells);
  a.gas_velocity_variance.resize(cells);
  a.particle_velocity_mean.assign(cells, Vec3::Zero());
  a.particle_velocity_variance.assign(cells, Vec3::Zero());
  a.solids_flux_mean.assign(cells, Vec3::Zero());
  a.solids_volume_fraction.assign(cells, 0.0);
  if (samples_ == 0) return a;
  for (std::size_t c = 0; c < cells; ++c) {
    a.void_fraction_mean[c] = eps_[c] / n;
    a.void_fraction_variance[c] = variance(eps_[c], eps2_[c], n);
    a.pressure_mean[c] = p_[c] / n;
    a.pressure_variance[c] = variance(p_[c], p2_[c], n);
    a.gas_velocity_mean[c] = u_[c] / n;
    for (int k = 0; k < 3; ++k) a.gas_velocity_variance[c][k] = variance(u_[c][k], u2_[c][k], n);
    a.solids_flux_mean[c] = volume_v_[c] / (n * cell_volume);
    a.solids_volume_fraction[c] = solids_volume_[c] / (n * cell_volume);
    if (solids_volume_[c] > 0.0) {
      a.particle_velocity_mean[c] = volume_v_[c] / solids_volume_[c];
      for (int k = 0; k < 3; ++k)
        a.particle_velocity_variance[c][k] = variance(volume_v_[c][k], volume_v2_[c][k], solids_volume_[c]);
    }
  }
  return a;
}

void FieldAverage::save_state(core::StateWriter& out) const {
  out.section("probes.field_average");
  out.value(samples_);
  for (const auto* v : {&eps_, &eps2_, &p_, &p2_, &solids_volume_}) out.values(*v);
  for (const auto* v : {&u_, &u2_, &volume_v_, &volume_v2_}) out.values(*v);
}

void FieldAverage::load_state(core::StateReader& in) {
  in.section("probes.field_average");
  samples_ = in.value<std::uint64_t>();
  const auto cells = static_cast<long>(eps_.size());
  for (auto* v : {&eps_, &eps2_, &p_, &p2_, &solids_volume_}) in.values(*v, "field average", cells);
  for (auto* v : {&u_, &u2_, &volume_v_, &volume_v2_}) in.values(*v, "field average", cells);
}

}  // namespace cfddem::probes
