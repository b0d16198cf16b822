#include "solver/void_fraction/particle_set.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::void_fraction {

namespace {

core::Real squared_distance_to_box(const grid::Box& box, const core::Vec3& p) {
  const core::Vec3 nearest = p.cwiseMax(box.lo).cwiseMin(box.hi);
  return (p - nearest).squaredNorm();
}

}  // namespace

void validate_particles(const grid::StructuredGrid& grid, const ParticleSet& particles) {
  if (particles.radii.size() != particles.centres.size()) {
    throw core::InputError("particles.radii", std::to_string(particles.radii.size()),
                           fmt::format("must hold one radius per centre ({})", particles.centres.size()));
  }
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const core::Real r = particles.radii[i];
    const core::Vec3& c = particles.centres[i];
    if (!std::isfinite(r) || !(r > 0)) {
      throw core::InputError(fmt::format("particles[{}].radius", i), fmt::format("{}", r),
                             "must be finite and positive");
    }
    if (!c.allFinite()) {
      throw core::InputError(fmt::format("particles[{}].centre", i), fmt::format("({}, {}, {})", c[0], c[1], c[2]),
                             "must be finite");
    }
    // A particle that only touches the box has no volume inside: treated as outside.
    if (squared_distance_to_box(grid.box(), c) >= r * r) {
      throw core::InputError(fmt::format("particles[{}]", i),
                             fmt::format("centre ({}, {}, {}) radius {}", c[0], c[1], c[2], r),
                             "must overlap the grid's box (a particle entirely outside the domain)");
    }
  }
}

}  // namespace cfddem::void_fraction
