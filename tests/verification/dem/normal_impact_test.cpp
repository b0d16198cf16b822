// Normal impact of two spheres and of a sphere on a wall against the closed form of the linear
// spring-dashpot (contact_material.hpp): rebound speed ratio e and contact duration
// t_c = pi / (omega_0 sqrt(1 - zeta^2)).
#include <catch2/catch.hpp>

#include <cmath>

#include "tests/verification/dem/impact_scene.hpp"

using namespace cfddem::dem;
using namespace cfddem::dem::testing;

namespace {
constexpr int kStepsPerContact = 200;

struct Rebound {
  double restitution;
  double duration;
  double expected_duration;
  double dt;
};

Rebound pair_impact(double e, double speed) {
  omp_set_num_threads(1);
  DemSettings s = free_space(e, TangentialModel::none, 0.0);
  resolve_contact_in(s, 0.5 * sphere_mass(), kStepsPerContact);
  Particles p;
  p.add(Vec3(0.025 - kRadius - 1e-5, 0.025, 0.025), Vec3(speed, 0.0, 0.0), kRadius, kDensity);
  p.add(Vec3(0.025 + kRadius + 1e-5, 0.025, 0.025), Vec3(-speed, 0.0, 0.0), kRadius, kDensity);
  Engine engine(p, s);
  const auto rec = run_through_contact(engine);
  const auto& v = engine.particles().velocity;
  const auto& id = engine.particles().id;
  const double v0 = id[0] == 0 ? v[0][0] : v[1][0], v1 = id[0] == 0 ? v[1][0] : v[0][0];
  return {(v1 - v0) / (2.0 * speed), static_cast<double>(rec.contact_steps) * s.time_step,
          collision_time(s.normal_stiffness, 0.5 * sphere_mass(), damping_ratio(e)), s.time_step};
}

Rebound wall_impact(double e, double speed) {
  omp_set_num_threads(1);
  DemSettings s = free_space(e, TangentialModel::none, 0.0);
  resolve_contact_in(s, sphere_mass(), kStepsPerContact);
  Particles p;
  p.add(Vec3(0.025, 0.025, kRadius + 1e-5), Vec3(0.0, 0.0, -speed), kRadius, kDensity);
  Engine engine(p, s);
  const auto rec = run_through_contact(engine);
  return {engine.particles().velocity[0][2] / speed, static_cast<double>(rec.contact_steps) * s.time_step,
          collision_time(s.normal_stiffness, sphere_mass(), damping_ratio(e)), s.time_step};
}
}  // namespace

TEST_CASE("two spheres rebound with the restitution coefficient within 0.5 %, after the closed-form contact time") {
  for (const double e : {0.9, 0.5, 1.0}) {
    const Rebound r = pair_impact(e, 0.5);
    INFO("e = " << e << ", measured " << r.restitution << ", contact " << r.duration << " s vs " << r.expected_duration);
    CHECK(std::abs(r.restitution / e - 1.0) < 0.005);
    // The contact is seen by whole steps: at most one step short or long at either end.
    CHECK(std::abs(r.duration - r.expected_duration) <= 2.0 * r.dt);
  }
}

TEST_CASE("a sphere rebounds from a wall with the restitution coefficient within 0.5 %, after the closed-form contact time") {
  for (const double e : {0.9, 0.5}) {
    const Rebound r = wall_impact(e, 0.5);
    INFO("e = " << e << ", measured " << r.restitution << ", contact " << r.duration << " s vs " << r.expected_duration);
    CHECK(std::abs(r.restitution / e - 1.0) < 0.005);
    CHECK(std::abs(r.duration - r.expected_duration) <= 2.0 * r.dt);
  }
  // The reference bed's figures (PHYSICS.md): pair 3.31e-5 s, wall 4.68e-5 s.
  const double m = sphere_mass();
  CHECK(collision_time(1e4, 0.5 * m, damping_ratio(0.9)) == Approx(3.31e-5).epsilon(0.005));
  CHECK(collision_time(1e4, m, damping_ratio(0.9)) == Approx(4.68e-5).epsilon(0.005));
}

TEST_CASE("the restitution does not depend on the impact speed (linear spring)") {
  CHECK(pair_impact(0.9, 0.05).restitution == Approx(pair_impact(0.9, 2.0).restitution).epsilon(0.003));
}
