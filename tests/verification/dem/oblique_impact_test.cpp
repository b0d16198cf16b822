// Oblique impact of a sphere on a wall with Coulomb friction against the rigid-body impulse theory
// (Maw, Barber & Fawcett 1976; Walton 1993; Foerster et al. 1994, Phys. Fluids 6:1108). With
// normal impulse J_n = m (v_n + v_n'), a solid sphere (I = 2/5 m R^2) that slides throughout the
// contact (psi = v_t / v_n above 7/2 mu (1 + e)) leaves with
//   v_t' = v_t - mu J_n / m,   omega' = 5/2 mu J_n / (m R);
// below that it sticks (rolls): the tangential impulse stays below mu J_n and the contact point's
// tangential velocity is reversed by the tangential spring: omega' R = 5/7 (1 + beta) v_t with
// 0 <= beta <= 1 (beta = 0 for a rigid rolling contact).
// For the linear model itself there is a closed form when the contact is elastic (e = 1, no
// dashpot): the contact point's slip obeys m_t d(v_cp)/dt = -k_t xi with the tangential mass
// m_t = m / (1 + m R^2 / I) = 2/7 m, so with k_t = 2/7 k_n it oscillates at the normal frequency
// sqrt(k_n / m) and the normal half period reverses it exactly: beta = 1, v_t' = 3/7 v_t,
// omega' R = 10/7 v_t. The ratio F_t / F_n = 2/7 psi is then constant through the contact, so the
// contact sticks throughout while psi < 7/2 mu.
#include <catch2/catch.hpp>

#include <cmath>

#include "tests/verification/dem/impact_scene.hpp"

using namespace cfddem::dem;
using namespace cfddem::dem::testing;

namespace {
constexpr double kMu = 0.3;
constexpr double kNormalSpeed = 0.2;  // overlap stays below 0.3 % of R: lever arm = R within that

struct Outcome {
  double v_n_out, v_t_out, omega;
};

Outcome oblique(double psi, double restitution = 0.9, double normal_speed = kNormalSpeed) {
  omp_set_num_threads(1);
  DemSettings s = free_space(restitution, TangentialModel::spring_history, kMu);
  resolve_contact_in(s, sphere_mass(), 200);
  Particles p;
  p.add(Vec3(0.01, 0.025, kRadius + 1e-6), Vec3(psi * normal_speed, 0.0, -normal_speed), kRadius, kDensity);
  Engine engine(p, s);
  run_through_contact(engine);
  const auto& q = engine.particles();
  // Travelling in +x over the floor, friction spins the sphere about +y.
  return {q.velocity[0][2], q.velocity[0][0], q.angular_velocity[0][1]};
}
}  // namespace

TEST_CASE("sliding regime: rebound velocity and spin follow the Coulomb-limited impulse") {
  for (const double psi : {3.0, 5.0, 10.0}) {
    const Outcome o = oblique(psi);
    const double impulse_per_mass = kNormalSpeed + o.v_n_out;  // J_n / m
    INFO("psi = " << psi << ": v_t' = " << o.v_t_out << ", omega' = " << o.omega);
    CHECK(o.v_n_out / kNormalSpeed == Approx(0.9).epsilon(0.005));
    CHECK(o.v_t_out == Approx(psi * kNormalSpeed - kMu * impulse_per_mass).epsilon(0.002));
    CHECK(o.omega * kRadius == Approx(2.5 * kMu * impulse_per_mass).epsilon(0.01));
  }
}

TEST_CASE("rolling regime: the tangential impulse stays below the Coulomb limit and the spin is that of a sticking contact") {
  for (const double psi : {0.2, 0.5}) {
    const Outcome o = oblique(psi);
    const double v_t = psi * kNormalSpeed;
    const double impulse_per_mass = kNormalSpeed + o.v_n_out;
    const double tangential_impulse = v_t - o.v_t_out;  // per mass
    INFO("psi = " << psi << ": v_t' = " << o.v_t_out << ", omega' R = " << o.omega * kRadius);
    CHECK(tangential_impulse > 0.0);
    CHECK(tangential_impulse < kMu * impulse_per_mass);
    // The same impulse spins the sphere: I d(omega) = R J_t.
    CHECK(o.omega * kRadius == Approx(2.5 * tangential_impulse).epsilon(0.01));
    const double beta = 7.0 / 5.0 * o.omega * kRadius / v_t - 1.0;
    CHECK(beta >= 0.0);
    CHECK(beta <= 1.0);
    CHECK(o.omega * kRadius < 2.5 * kMu * impulse_per_mass);  // less spin than sliding would give
  }
}

TEST_CASE("elastic sticking impact: the linear tangential spring reverses the slip exactly") {
  // The closed form takes the lever arm as R; the wall contact's arm is R - delta, so the impact is
  // slow enough that delta stays below 0.02 % of R (at 0.2 m/s it reaches 0.4 % and moves v_t' by 0.6 %).
  constexpr double kSlow = 0.01;
  for (const double psi : {0.2, 0.5, 1.0}) {  // below 7/2 mu = 1.05
    const Outcome o = oblique(psi, 1.0, kSlow);
    const double v_t = psi * kSlow;
    const double beta = -(o.v_t_out - o.omega * kRadius) / v_t;
    INFO("psi = " << psi << ": v_t' = " << o.v_t_out << ", omega' R = " << o.omega * kRadius << ", beta = " << beta);
    CHECK(o.v_n_out == Approx(kSlow).epsilon(1e-4));
    CHECK(beta == Approx(1.0).epsilon(1e-3));
    CHECK(o.v_t_out == Approx(3.0 / 7.0 * v_t).epsilon(1e-3));
    CHECK(o.omega * kRadius == Approx(10.0 / 7.0 * v_t).epsilon(1e-3));
  }
}
