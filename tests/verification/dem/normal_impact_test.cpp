// Normal impact of two spheres and of a sphere on a wall against the closed form of the force-clipped
// linear spring-dashpot (contact_material.hpp): rebound speed ratio clipped_restitution(zeta) and
// contact duration clipped_contact_duration, with zeta set from the nominal e. The clipped law
// rebounds more elastically than e (0.902 for 0.9, 0.550 for 0.5); fine steps (2,000 per contact)
// hold the integrator's own error below the 0.05 % the rebound is checked to, so the test tells the
// two apart.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "tests/verification/dem/impact_scene.hpp"

using namespace cfddem::dem;
using namespace cfddem::dem::testing;

namespace {
constexpr int kStepsPerContact = 2000;

struct Rebound {
  double restitution;
  double duration;
  double expected_duration;
  double dt;
  double largest_pull;  // the most attractive normal force seen on the first sphere (N); 0 if it never pulled
};

Rebound pair_impact(double e, double speed) {
  omp_set_num_threads(1);
  DemSettings s = free_space(e, TangentialModel::none, 0.0);
  resolve_contact_in(s, 0.5 * sphere_mass(), kStepsPerContact);
  Particles p;
  p.add(Vec3(0.025 - kRadius - 1e-5, 0.025, 0.025), Vec3(speed, 0.0, 0.0), kRadius, kDensity);
  p.add(Vec3(0.025 + kRadius + 1e-5, 0.025, 0.025), Vec3(-speed, 0.0, 0.0), kRadius, kDensity);
  Engine engine(p, s);
  // The left sphere is pushed towards -x; a force towards +x would pull it back to its partner.
  double pull = 0.0;
  const auto rec = run_through_contact(engine, [&](const Engine& en) {
    const auto& q = en.particles();
    pull = std::max(pull, q.id[0] == 0 ? q.force[0][0] : q.force[1][0]);
  });
  const auto& v = engine.particles().velocity;
  const auto& id = engine.particles().id;
  const double v0 = id[0] == 0 ? v[0][0] : v[1][0], v1 = id[0] == 0 ? v[1][0] : v[0][0];
  return {(v1 - v0) / (2.0 * speed), static_cast<double>(rec.contact_steps) * s.time_step,
          clipped_contact_duration(s.normal_stiffness, 0.5 * sphere_mass(), damping_ratio(e)), s.time_step, pull};
}

Rebound wall_impact(double e, double speed) {
  omp_set_num_threads(1);
  DemSettings s = free_space(e, TangentialModel::none, 0.0);
  resolve_contact_in(s, sphere_mass(), kStepsPerContact);
  Particles p;
  p.add(Vec3(0.025, 0.025, kRadius + 1e-5), Vec3(0.0, 0.0, -speed), kRadius, kDensity);
  Engine engine(p, s);
  double pull = 0.0;  // the floor pushes towards +z
  const auto rec = run_through_contact(engine, [&](const Engine& en) { pull = std::max(pull, -en.particles().force[0][2]); });
  return {engine.particles().velocity[0][2] / speed, static_cast<double>(rec.contact_steps) * s.time_step,
          clipped_contact_duration(s.normal_stiffness, sphere_mass(), damping_ratio(e)), s.time_step, pull};
}
}  // namespace

TEST_CASE("the clipped law's closed form: 0.902 for e = 0.9, elastic unchanged, always above e") {
  CHECK(clipped_restitution(damping_ratio(0.9)) == Approx(0.902026).epsilon(1e-6));
  CHECK(clipped_restitution(damping_ratio(0.5)) == Approx(0.550283).epsilon(1e-6));
  CHECK(clipped_restitution(0.0) == 1.0);
  for (const double e : {0.05, 0.3, 0.7, 0.95}) CHECK(clipped_restitution(damping_ratio(e)) > e);
  // Without damping the contact lasts the half period pi / omega_0.
  CHECK(clipped_contact_duration(100.0, 1.0, 0.0) == Approx(kPi / 10.0).epsilon(1e-15));
}

TEST_CASE("two spheres rebound with the clipped law's restitution within 0.05 %, after its contact time, never pulling") {
  for (const double e : {0.9, 0.5, 1.0}) {
    const Rebound r = pair_impact(e, 0.5);
    const double expected = clipped_restitution(damping_ratio(e));
    INFO("e = " << e << ", measured " << r.restitution << " vs " << expected << ", contact " << r.duration << " s vs "
                << r.expected_duration);
    CHECK(std::abs(r.restitution / expected - 1.0) < 5e-4);
    // The contact is seen by whole steps: at most one step short or long at either end.
    CHECK(std::abs(r.duration - r.expected_duration) <= 2.0 * r.dt);
    CHECK(r.largest_pull == 0.0);
  }
}

TEST_CASE("a sphere rebounds from a wall with the clipped law's restitution within 0.05 %, after its contact time, never pulled") {
  for (const double e : {0.9, 0.5}) {
    const Rebound r = wall_impact(e, 0.5);
    const double expected = clipped_restitution(damping_ratio(e));
    INFO("e = " << e << ", measured " << r.restitution << " vs " << expected << ", contact " << r.duration << " s vs "
                << r.expected_duration);
    CHECK(std::abs(r.restitution / expected - 1.0) < 5e-4);
    CHECK(std::abs(r.duration - r.expected_duration) <= 2.0 * r.dt);
    CHECK(r.largest_pull == 0.0);
  }
  // The reference bed's figures (solver/README.md section 8): pair 3.31e-5 s, wall 4.68e-5 s.
  const double m = sphere_mass();
  CHECK(collision_time(1e4, 0.5 * m, damping_ratio(0.9)) == Approx(3.31e-5).epsilon(0.005));
  CHECK(collision_time(1e4, m, damping_ratio(0.9)) == Approx(4.68e-5).epsilon(0.005));
}

TEST_CASE("the restitution does not depend on the impact speed (linear spring)") {
  CHECK(pair_impact(0.9, 0.05).restitution == Approx(pair_impact(0.9, 2.0).restitution).epsilon(0.003));
}
