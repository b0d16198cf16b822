#include "solver/simulation/probe_point_intervals.hpp"

#include <cmath>
#include <limits>

#include "solver/interpolation/trilinear.hpp"
#include "solver/simulation/probe_points.hpp"

namespace cfddem::simulation {

using core::Real;
using core::Vec3;

namespace {

// Per point: void fraction, pressure, gas velocity (3), solids fraction, solids flux (3).
constexpr std::size_t kQuantities = 9;
enum Quantity : std::size_t { kEps = 0, kPressure = 1, kGas = 2, kSolids = 5, kFlux = 6 };

std::vector<Vec3> all_points(const scene::Probes& probes) {
  std::vector<Vec3> out;
  for (const auto& line : probes.lines)
    for (const auto& p : line_points(line)) out.push_back(p.x);
  for (const auto& plane : probes.planes)
    for (const auto& p : plane_points(plane)) out.push_back(p.x);
  return out;
}

}  // namespace

ProbePointIntervals::ProbePointIntervals(const scene::Probes& probes)
    : points_(all_points(probes)), batches_(kQuantities * points_.size()) {
  sample_.assign(batches_.quantities(), 0.0);
}

void ProbePointIntervals::add(const grid::StructuredGrid& g, const std::vector<Real>& void_fraction,
                              const std::vector<Real>& pressure, const std::vector<Vec3>& gas_velocity,
                              const probes::BinnedSolids& solids) {
  const interpolation::Trilinear at;  // as the averages' lines are sampled
  const Real cell_volume = g.cell_volume();
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const Vec3& x = points_[k];
    Real* q = &sample_[k * kQuantities];
    q[kEps] = at.at(g, void_fraction, x);
    q[kPressure] = at.at(g, pressure, x);
    const Vec3 u = at.at(g, gas_velocity, x);
    const Vec3 flux = at.at(g, solids.volume_velocity, x) / cell_volume;
    q[kSolids] = at.at(g, solids.volume, x) / cell_volume;
    for (int a = 0; a < 3; ++a) {
      q[kGas + a] = u[a];
      q[kFlux + a] = flux[a];
    }
  }
  batches_.add(sample_);
}

PointInterval ProbePointIntervals::at(std::size_t point) const {
  const std::size_t base = point * kQuantities;
  const auto single = [&](std::size_t q) { return probes::half_width(batches_, {{base + q, 1.0}}, kLevel); };
  PointInterval out{};
  out.void_fraction = single(kEps);
  out.pressure = single(kPressure);
  for (int a = 0; a < 3; ++a) out.gas_velocity[a] = single(kGas + a);
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  const Real phi = batches_.mean(base + kSolids);
  if (!(phi > 0)) {
    out.particle_velocity = Vec3::Constant(nan);
    out.particle_speed_mean = 0;
    out.particle_speed = nan;
    return out;
  }
  Vec3 v;
  for (int a = 0; a < 3; ++a) v[a] = batches_.mean(base + kFlux + a) / phi;
  for (int a = 0; a < 3; ++a)
    out.particle_velocity[a] = probes::half_width(batches_, {{base + kFlux + a, 1 / phi}, {base + kSolids, -v[a] / phi}}, kLevel);
  const Real speed = v.norm();
  out.particle_speed_mean = speed;
  if (speed > 0) {
    std::vector<std::pair<std::size_t, Real>> c{{base + kSolids, -speed / phi}};
    for (int a = 0; a < 3; ++a) c.emplace_back(base + kFlux + a, v[a] / (speed * phi));
    out.particle_speed = probes::half_width(batches_, c, kLevel);
  } else {
    out.particle_speed = nan;
  }
  return out;
}

}  // namespace cfddem::simulation
