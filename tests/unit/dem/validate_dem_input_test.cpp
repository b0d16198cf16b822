#include <catch2/catch.hpp>

#include "solver/core/input_error.hpp"
#include "solver/dem/dem_engine.hpp"

using namespace cfddem::dem;
using cfddem::core::InputError;

namespace {
constexpr double kR = 0.5 * 1.545e-3;

DemSettings reference_box() {
  DemSettings s;
  s.walls.lo = Vec3::Zero();
  s.walls.hi = Vec3(0.09, 0.008, 0.5);
  return s;
}
Particles two_spheres(double gap) {
  Particles p;
  p.add(Vec3(0.04, 0.004, 0.01), Vec3::Zero(), kR, 1150.0);
  p.add(Vec3(0.04 + 2 * kR + gap, 0.004, 0.01), Vec3::Zero(), kR, 1150.0);
  return p;
}
std::string field_of(const Particles& p, const DemSettings& s) {
  try {
    Engine e(p, s);
  } catch (const InputError& err) {
    return err.field() + " | " + err.what();
  }
  return "accepted";
}
}  // namespace

TEST_CASE("the reference bed's time step is accepted: dt / t_c = 0.151") {
  Engine engine(two_spheres(1e-4), reference_box());
  CHECK(engine.shortest_collision_time() == Approx(3.31e-5).epsilon(0.003));
}

TEST_CASE("a time step above 0.2 of the collision time is refused with the ratio and the largest step") {
  DemSettings s = reference_box();
  s.time_step = 1e-5;
  const std::string message = field_of(two_spheres(1e-4), s);
  CHECK(message.rfind("time_step |", 0) == 0);
  CHECK(message.find("3.31e-05 s") != std::string::npos);
  CHECK(message.find("0.302") != std::string::npos);
  CHECK(message.find("6.62e-06 s") != std::string::npos);
}

TEST_CASE("bad particles and properties are refused, naming the field") {
  CHECK(field_of(two_spheres(-0.2 * kR), reference_box()).rfind("particles[0] |", 0) == 0);  // 20 % overlap
  CHECK(field_of(two_spheres(-0.01 * kR), reference_box()) == "accepted");              // 1 % is tolerated
  Particles outside = two_spheres(1e-4);
  outside.position[1][2] = -0.001;
  CHECK(field_of(outside, reference_box()).rfind("particles[1].position |", 0) == 0);
  Particles in_wall = two_spheres(1e-4);
  in_wall.position[0][1] = 0.5 * kR;
  CHECK(field_of(in_wall, reference_box()).rfind("particles[0].position |", 0) == 0);
  Particles zero_radius = two_spheres(1e-4);
  zero_radius.radius[0] = 0.0;
  CHECK(field_of(zero_radius, reference_box()).rfind("particles[0].radius |", 0) == 0);
  DemSettings s = reference_box();
  s.normal_stiffness = -1.0;
  CHECK(field_of(two_spheres(1e-4), s).rfind("normal_stiffness |", 0) == 0);
  s = reference_box();
  s.restitution = 0.0;
  CHECK(field_of(two_spheres(1e-4), s).rfind("restitution |", 0) == 0);
  s = reference_box();
  s.walls.friction[4] = -0.1;
  CHECK(field_of(two_spheres(1e-4), s).rfind("walls.friction[4] |", 0) == 0);
  CHECK(field_of(Particles{}, reference_box()).rfind("particles |", 0) == 0);
}

TEST_CASE("physics that is off allocates nothing") {
  DemSettings s = reference_box();
  s.tangential = TangentialModel::none;
  Engine frictionless(two_spheres(1e-4), s);
  CHECK_FALSE(frictionless.particles().rotates());
  CHECK(frictionless.particles().torque.empty());
  s.tangential = TangentialModel::viscous;
  Engine viscous(two_spheres(1e-4), s);
  CHECK(viscous.particles().rotates());
}
