#include "solver/simulation/initial_bed.hpp"

#include <cmath>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "solver/dem/bed_file.hpp"

namespace cfddem::simulation {

namespace {

void check_matches(const dem::Particles& p, const scene::Scene& s) {
  const auto off = [](double a, double b) { return std::abs(a / b - 1.0) > 1e-6; };
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (off(2 * p.radius[i], s.particle_diameter) || off(p.density(i), s.particle_density)) {
      throw core::InputError("scene.particles.initial.bed_file", s.initial.bed_file.string(),
                             fmt::format("holds particle {} of d = {} m, rho = {} kg/m3; the scene says d = {}, rho = {}",
                                         p.id[i], 2 * p.radius[i], p.density(i), s.particle_diameter,
                                         s.particle_density));
    }
    // A bed at rest presses into the walls by its contact overlap; allow what the DEM allows.
    const double slack = s.dem.overlap_tolerance * p.radius[i];
    for (int a = 0; a < 3; ++a) {
      if (p.position[i][a] - p.radius[i] < -slack || p.position[i][a] + p.radius[i] > s.domain[a] + slack) {
        throw core::InputError("scene.particles.initial.bed_file", s.initial.bed_file.string(),
                               fmt::format("holds particle {} outside the domain", p.id[i]));
      }
    }
  }
}

}  // namespace

dem::Particles initial_bed(const scene::Scene& s) {
  if (s.initial.pour) {
    dem::PourSpec pour = *s.initial.pour;
    pour.radius = s.particle_diameter / 2;
    pour.density = s.particle_density;
    pour.box_lo = core::Vec3::Zero();
    pour.box_hi = s.domain;
    try {
      return dem::poured_bed(pour);
    } catch (const core::InputError& e) {
      throw core::InputError("scene.particles.initial.pour." + e.field(), e.value(), e.rule());
    }
  }
  auto particles = [&] {
    try {
      return dem::read_bed_csv(s.initial.bed_file);
    } catch (const core::InputError& e) {
      if (e.field() != "bed") throw;  // file:line errors name themselves
      throw core::InputError("scene.particles.initial.bed_file", e.value(), e.rule());
    }
  }();
  check_matches(particles, s);
  return particles;
}

}  // namespace cfddem::simulation
