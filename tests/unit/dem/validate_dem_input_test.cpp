#include <catch2/catch.hpp>

#include <random>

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

// The overlap check against brute force over all pairs: random polydisperse beds, some with
// overlaps beyond the tolerance, are refused exactly when some pair overlaps too much.
TEST_CASE("initial overlaps are found exactly as a brute-force search over all pairs finds them") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  DemSettings s = reference_box();
  s.time_step = 1e-7;  // below the collision time of the smallest sphere: only overlaps can refuse a bed
  int refused = 0;
  for (int bed = 0; bed < 200; ++bed) {
    Particles p;
    const int n = 40 + bed % 60;
    for (int i = 0; i < n; ++i) {
      const double r = kR * (0.3 + 1.7 * u(rng));
      const Vec3 x(r + (0.09 - 2 * r) * u(rng), r + (0.008 - 2 * r) * u(rng), r + (0.1 - 2 * r) * u(rng));
      p.add(x, Vec3::Zero(), r, 1150.0);
    }
    bool brute = false;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j)
        brute |= p.radius[i] + p.radius[j] - (p.position[j] - p.position[i]).norm() >
                 s.overlap_tolerance * std::min(p.radius[i], p.radius[j]);
    const std::string verdict = field_of(p, s);
    INFO("bed " << bed << ": " << verdict);
    CHECK((verdict == "accepted") == !brute);
    CHECK((verdict.find("initial overlaps") != std::string::npos) == brute);
    refused += brute;
  }
  CHECK(refused > 20);  // both verdicts are exercised
  CHECK(refused < 180);
}

// 100,000 particles in one place: the first pair ends the check (a pair list would hold 5e9 pairs).
TEST_CASE("a pile of particles at one point is refused at the first pair") {
  Particles p;
  for (int i = 0; i < 100000; ++i) p.add(Vec3(0.04, 0.004, 0.01), Vec3::Zero(), kR, 1150.0);
  CHECK_THAT(field_of(p, reference_box()), Catch::Matchers::Contains("particles[0] |") &&
                                               Catch::Matchers::Contains("with particle 1"));
}
