// Conservation laws of the contact model: with e = 1 and no friction the total energy of a
// granular gas is conserved over many collisions; in particle-particle collisions (with friction,
// damping, rolling resistance) total linear and angular momentum are conserved to round-off.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "tests/verification/dem/impact_scene.hpp"

using namespace cfddem::dem;
using namespace cfddem::dem::testing;

namespace {
// Random non-overlapping spheres in a cube of edge `edge` centred in the box.
Particles gas(int n, double edge, double speed, bool polydisperse, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles p;
  const Vec3 centre = Vec3::Constant(0.025);
  while (static_cast<int>(p.size()) < n) {
    const double r = polydisperse ? kRadius * (1.0 + 0.3 * u(rng)) : kRadius;
    const Vec3 x = centre + 0.5 * edge * Vec3(u(rng), u(rng), u(rng));
    bool free = true;
    for (std::size_t j = 0; j < p.size(); ++j) free = free && (x - p.position[j]).norm() > r + p.radius[j];
    if (free) p.add(x, speed * Vec3(u(rng), u(rng), u(rng)), r, kDensity);
  }
  return p;
}

Vec3 momentum(const Particles& p) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) sum += p.mass[i] * p.velocity[i];
  return sum;
}

Vec3 angular_momentum(const Particles& p) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    sum += p.mass[i] * p.position[i].cross(p.velocity[i]);
    if (p.rotates()) sum += p.angular_velocity[i] / p.inverse_inertia[i];
  }
  return sum;
}
}  // namespace

TEST_CASE("e = 1, no friction: total energy of a granular gas in a walled box is conserved over many collisions") {
  omp_set_num_threads(1);  // 60 particles: threads would only add start-up cost
  DemSettings s = free_space(1.0, TangentialModel::none, 0.0);
  s.walls.lo = Vec3::Constant(0.025 - 0.006);
  s.walls.hi = Vec3::Constant(0.025 + 0.006);
  resolve_contact_in(s, 0.5 * sphere_mass(), 50);
  Engine engine(gas(60, 0.010, 1.0, true, 5), s);
  const double e0 = engine.particles().kinetic_energy();
  long collisions = 0, samples = 0;
  double worst = 0.0;
  bool touching = false;
  for (int step = 0; step < 100000; ++step) {
    engine.run(1);
    const bool now = engine.pair_contacts() + engine.wall_contacts() > 0;
    if (now && !touching) ++collisions;
    touching = now;
    // Kinetic energy is the total energy whenever nothing touches (no potential in free flight).
    if (!now) {
      worst = std::max(worst, std::abs(engine.particles().kinetic_energy() / e0 - 1.0));
      ++samples;
    }
  }
  INFO(collisions << " contact episodes, " << samples << " contact-free samples, worst relative energy error " << worst);
  CHECK(collisions > 300);
  CHECK(samples > 1000);
  // Leapfrog is symplectic: the energy error of each contact is O((dt/t_c)^2) and does not drift.
  CHECK(worst < 2e-3);
}

TEST_CASE("linear and angular momentum are conserved in particle-particle collisions with friction and damping") {
  for (const bool rolling : {false, true}) {
    omp_set_num_threads(1);  // threads agree to round-off: tests/unit/dem/engine_threads_test.cpp
    DemSettings s = free_space(0.7, TangentialModel::spring_history, 0.4);
    if (rolling) s.rolling_friction = 0.1;
    resolve_contact_in(s, 0.5 * sphere_mass() * 0.7 * 0.7 * 0.7, 20);
    // Equal radii with rolling resistance: the constant-torque model (seed Eq. B1) conserves angular
    // momentum only when r_i = r_j; without it any radii do.
    Particles p = gas(80, 0.012, 0.5, !rolling, 9);
    for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] -= 1.0 * (p.position[i] - Vec3::Constant(0.025)) / 0.006;
    Engine engine(p, s);
    engine.run(1);
    const Vec3 p0 = momentum(engine.particles()), l0 = angular_momentum(engine.particles());
    const double p_scale = 80 * sphere_mass() * 0.5, l_scale = p_scale * 0.006;
    long contacts = 0;
    for (int step = 0; step < 8000; ++step) {
      engine.run(1);
      contacts += engine.pair_contacts();
    }
    INFO("rolling resistance " << rolling << ", contact-steps " << contacts);
    CHECK(contacts > 3000);
    CHECK(engine.wall_contacts() == 0);
    CHECK((momentum(engine.particles()) - p0).norm() < 1e-12 * p_scale);
    CHECK((angular_momentum(engine.particles()) - l0).norm() < 1e-12 * l_scale);
  }
}
