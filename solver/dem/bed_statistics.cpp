#include "solver/dem/bed_statistics.hpp"

#include <algorithm>

namespace cfddem::dem {

BedStatistics bed_statistics(const Engine& engine) {
  constexpr Real kPi = 3.14159265358979323846;
  const Particles& p = engine.particles();
  const BoxWalls& box = engine.settings().walls;
  BedStatistics s;
  s.particles = static_cast<long>(p.size());
  Real mass = 0.0, moment = 0.0, volume = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Real z = p.position[i][2] - box.lo[2];
    mass += p.mass[i];
    moment += p.mass[i] * z;
    volume += 4.0 / 3.0 * kPi * p.radius[i] * p.radius[i] * p.radius[i];
    s.highest_centre = std::max(s.highest_centre, z);
  }
  s.height = 2.0 * moment / mass;
  s.solid_fraction = volume / ((box.hi[0] - box.lo[0]) * (box.hi[1] - box.lo[1]) * s.height);
  s.kinetic_energy = p.kinetic_energy();
  s.contacts_per_particle = 2.0 * static_cast<Real>(engine.pair_contacts()) / static_cast<Real>(p.size());
  return s;
}

}  // namespace cfddem::dem
