// Cundall-Strack history belongs to one contact: once a contact opens, its spring must not leak into
// the next contact of the same pair or the same wall. A sticking impact leaves a stretched spring
// at separation; a second impact of the same engine, with the tangential motion turned by 90 degrees
// (a stale spring would then pull sideways), must give the rebound of a fresh engine bit for bit,
// with the neighbour list kept or rebuilt in between.
#include <catch2/catch.hpp>

#include "tests/verification/dem/impact_scene.hpp"

using namespace cfddem::dem;
using namespace cfddem::dem::testing;

namespace {
constexpr double kSpeed = 0.2;

struct Rebound {
  Vec3 velocity, spin;
};

Rebound rebound_of(const Engine& engine) {
  return {engine.particles().velocity.back(), engine.particles().angular_velocity.back()};
}

void place(Engine& engine, const Particles& start) {
  Particles& p = engine.particles();
  p.position = start.position;
  p.velocity = start.velocity;
  p.angular_velocity.assign(p.size(), Vec3::Zero());
}

// A sphere falling onto the floor (z = 0) with psi = 0.3 (the sticking regime) along `tangent`.
Particles wall_impact(const Vec3& tangent) {
  Particles p;
  p.add(Vec3(0.025, 0.025, kRadius + 1e-6), 0.3 * kSpeed * tangent - Vec3(0.0, 0.0, kSpeed), kRadius, kDensity);
  return p;
}

// Two spheres meeting along x with a relative tangential velocity of half the normal one along `tangent`.
Particles pair_impact(const Vec3& tangent) {
  Particles p;
  p.add(Vec3(0.025, 0.025, 0.025), 0.05 * tangent, kRadius, kDensity);
  p.add(Vec3(0.025 + 2 * kRadius + 1e-6, 0.025, 0.025), Vec3(-kSpeed, 0.0, 0.0) - 0.05 * tangent, kRadius, kDensity);
  return p;
}

// Runs `first`, then `second` in the same engine, and `second` alone in a fresh engine.
void check_second_contact_is_fresh(const DemSettings& s, const Particles& first, const Particles& second, bool rebuild) {
  Engine fresh(second, s);
  run_through_contact(fresh);
  const Rebound expected = rebound_of(fresh);
  Engine engine(first, s);
  run_through_contact(engine);
  REQUIRE(rebound_of(engine).spin.norm() > 0.0);
  if (rebuild) {  // move everything apart by many skins first, so the list is rebuilt
    for (Vec3& x : engine.particles().position) x.x() = 0.005 + 2.0 * (x.x() - 0.025);
    engine.run(1);
  }
  place(engine, second);
  run_through_contact(engine);
  const Rebound got = rebound_of(engine);
  CHECK(got.velocity == expected.velocity);
  CHECK(got.spin == expected.spin);
}
}  // namespace

TEST_CASE("a wall contact that opens and closes again starts with no tangential history") {
  omp_set_num_threads(1);
  DemSettings s = free_space(0.9, TangentialModel::spring_history, 0.3);
  resolve_contact_in(s, sphere_mass(), 200);
  check_second_contact_is_fresh(s, wall_impact(Vec3::UnitX()), wall_impact(Vec3::UnitY()), false);
}

TEST_CASE("a particle pair that separates and collides again starts with no tangential history") {
  omp_set_num_threads(1);
  DemSettings s = free_space(0.9, TangentialModel::spring_history, 0.3);
  resolve_contact_in(s, 0.5 * sphere_mass(), 200);
  for (const bool rebuild : {false, true}) {
    INFO((rebuild ? "the list is rebuilt between the contacts" : "the list is kept between the contacts"));
    check_second_contact_is_fresh(s, pair_impact(Vec3::UnitY()), pair_impact(Vec3::UnitZ()), rebuild);
  }
}
