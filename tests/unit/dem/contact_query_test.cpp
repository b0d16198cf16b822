// The read-only contact query recomputes what the contact loop computes: two spheres with a known
// overlap give k_n delta + gamma d(delta)/dt, and one engine step from the same state applies exactly
// that force (and, with rolling resistance, mu_r times the Eq. B1 torque per unit coefficient).
#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>

#include "solver/dem/contact_material.hpp"
#include "solver/dem/contact_query.hpp"

using namespace cfddem::dem;

namespace {
constexpr double kRadius = 0.7725e-3, kDensity = 1150.0, kOverlap = 1e-5;  // the reference particle

DemSettings settings(double rolling) {
  DemSettings s;
  s.walls.lo = Vec3::Zero();
  s.walls.hi = Vec3(0.01, 0.01, 0.01);
  s.gravity = Vec3::Zero();
  s.tangential = TangentialModel::none;
  s.rolling_friction = rolling;
  return s;
}

Particles pair(double floor_gap) {
  Particles p;
  p.add(Vec3(0.005, 0.005, 0.005), Vec3(0.01, 0, 0), kRadius, kDensity);
  p.add(Vec3(0.005 + 2 * kRadius - kOverlap, 0.005, 0.005), Vec3(-0.02, 0, 0), kRadius, kDensity);
  p.add(Vec3(0.002, 0.002, kRadius + floor_gap), Vec3::Zero(), kRadius, kDensity);  // on the floor
  return p;
}
}  // namespace

TEST_CASE("contact_normal_forces gives k_n delta + gamma d(delta)/dt for two touching spheres", "[dem][query]") {
  omp_set_num_threads(1);
  const Engine engine(pair(3e-3), settings(0.0));
  const auto contacts = contact_normal_forces(engine, 0);
  REQUIRE(contacts.size() == 1);
  const auto& c = contacts[0];
  CHECK(c.partner == 1);
  CHECK((c.normal - Vec3(1, 0, 0)).norm() < 1e-12);
  const auto& p = engine.particles();
  const double gamma = dashpot_coefficient(1e4, effective_mass(p.mass[0], p.mass[1]), damping_ratio(0.9));
  CHECK(c.force == Approx(1e4 * kOverlap + gamma * 0.03).epsilon(1e-9));
  CHECK(contact_normal_forces(engine, 2).empty());
}

TEST_CASE("contact_normal_forces finds a wall contact with the wall dashpot", "[dem][query]") {
  const Engine engine(pair(-kOverlap), settings(0.0));
  const auto contacts = contact_normal_forces(engine, 2);
  REQUIRE(contacts.size() == 1);
  CHECK(contacts[0].partner == -1 - 4);  // the floor: axis 2, lower face
  CHECK(contacts[0].normal.z() == -1.0);
  CHECK(contacts[0].force == Approx(1e4 * kOverlap).epsilon(1e-9));  // at rest: spring only
}

TEST_CASE("the query matches the force and rolling torque of one engine step from the same state", "[dem][query]") {
  omp_set_num_threads(1);
  const double mu_r = 0.1;
  Engine engine(pair(3e-3), settings(mu_r));
  engine.particles().angular_velocity[0] = Vec3(0, 0, 3.0);
  engine.particles().angular_velocity[1] = Vec3(0, 1.0, -1.0);
  const auto contacts = contact_normal_forces(engine, 0);
  REQUIRE(contacts.size() == 1);
  CHECK((contacts[0].relative_spin - Vec3(0, -1.0, 4.0)).norm() < 1e-12);
  const Vec3 rolling = rolling_torque_per_coefficient(contacts, kRadius);
  CHECK(rolling.norm() == Approx(std::abs(contacts[0].force) * kRadius));
  CHECK(rolling.dot(contacts[0].relative_spin) < 0);  // resists the relative spin
  engine.run(1);  // forces at x^0, v^{-1/2}: the state the query read
  const auto& p = engine.particles();
  const int k = index_of_id(p, 0);  // the engine may have reordered the particles
  REQUIRE(k >= 0);
  CHECK((p.force[k] + contacts[0].force * contacts[0].normal).norm() < 1e-12 * std::abs(contacts[0].force));
  CHECK((p.torque[k] - mu_r * rolling).norm() < 1e-12 * rolling.norm());
  CHECK(index_of_id(p, 7) == -1);
}
