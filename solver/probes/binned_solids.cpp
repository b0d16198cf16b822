#include "solver/probes/binned_solids.hpp"

namespace cfddem::probes {

namespace {
constexpr Real kPi = 3.14159265358979323846;
}  // namespace

void bin_solids(const grid::StructuredGrid& grid, const ParticleSample& particles, BinnedSolids& out) {
  out.volume.assign(grid.cell_count(), 0.0);
  out.volume_velocity.assign(grid.cell_count(), Vec3::Zero());
  out.volume_velocity_squared.assign(grid.cell_count(), Vec3::Zero());
  for (std::size_t i = 0; i < particles.position.size(); ++i) {
    const auto cell = grid.locate(particles.position[i]);
    if (!cell) continue;
    const std::size_t n = grid.linear(*cell);
    const Real r = particles.radius[i];
    const Real volume = 4.0 / 3.0 * kPi * r * r * r;
    const Vec3& v = particles.velocity[i];
    out.volume[n] += volume;
    out.volume_velocity[n] += volume * v;
    out.volume_velocity_squared[n] += volume * v.cwiseProduct(v);
  }
}

}  // namespace cfddem::probes
