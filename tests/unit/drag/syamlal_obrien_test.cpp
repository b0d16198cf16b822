// Syamlal & O'Brien (1988) against the two relations it is built from: Garside & Al-Dibouni's (1977)
// correlation of the terminal velocity of a suspension, and Dalla Valle's single-sphere drag.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "solver/drag/drag_law.hpp"

using namespace cfddem::drag;

namespace {
constexpr Real kRhoG = 1.125, kMu = 1.8e-5, kD = 1.545e-3, kRhoP = 1150.0, kG = 9.81;
constexpr Real kPi = 3.14159265358979323846;
SlipState state(Real eps, Real slip) { return {eps, slip, kD, kRhoG, kMu}; }

Real bisect(const std::function<Real(Real)>& f, Real lo, Real hi) {
  for (int i = 0; i < 200; ++i) {
    const Real mid = 0.5 * (lo + hi);
    (f(lo) < 0) == (f(mid) < 0) ? lo = mid : hi = mid;
  }
  return 0.5 * (lo + hi);
}
Real reynolds(Real slip) { return kRhoG * kD * slip / kMu; }
}  // namespace

TEST_CASE("Syamlal-O'Brien's V_r solves Garside & Al-Dibouni's relation exactly", "[drag][syamlal_obrien]") {
  for (const Real eps : {0.4, 0.6, 0.85, 0.9, 1.0}) {
    const Real a = std::pow(eps, 4.14);
    const Real b = eps <= 0.85 ? 0.8 * std::pow(eps, 1.28) : std::pow(eps, 2.65);
    for (const Real re : {0.01, 1.0, 30.0, 500.0, 5000.0}) {
      const Real vr = SyamlalOBrien::terminal_velocity_ratio(eps, re);
      INFO("eps " << eps << " Re " << re);
      if (eps < 1.0) {
        // (V_r - A)/(B - V_r) = 0.06 Re_t with Re_t = Re / V_r the single sphere's terminal Reynolds number.
        CHECK((vr - a) / (b - vr) == Approx(0.06 * re / vr).epsilon(1e-9));
        CHECK(vr > a);
        CHECK(vr < b);
      } else {
        CHECK(vr == Approx(1.0).epsilon(1e-12));  // one sphere in unbounded gas
      }
    }
    // Creeping flow: A (Richardson-Zaki with n - 1 = 4.14); inertial flow: B.
    CHECK(SyamlalOBrien::terminal_velocity_ratio(eps, 0.0) == Approx(a).epsilon(1e-12));
    CHECK(SyamlalOBrien::terminal_velocity_ratio(eps, 1e9) == Approx(b).epsilon(1e-6));
  }
  // c1 = 0.8 and d1 = 2.65 make B continuous at eps = 0.85 to 0.06 %.
  CHECK(0.8 * std::pow(0.85, 1.28) == Approx(std::pow(0.85, 2.65)).epsilon(6e-4));
}

TEST_CASE("Syamlal-O'Brien: a suspension in equilibrium slips at V_r times the terminal velocity", "[drag][syamlal_obrien]") {
  // One sphere (Dalla Valle): 0.75 C_d Re (mu/d^2) v_t = (rho_p - rho_g) g, i.e. C_d Re^2 = 4/3 Ar.
  const Real archimedes = kRhoG * (kRhoP - kRhoG) * kG * kD * kD * kD / (kMu * kMu);
  const Real vt = bisect(
      [&](Real v) { return SyamlalOBrien::dalla_valle_cd_re(reynolds(v)) * reynolds(v) - 4.0 / 3.0 * archimedes; },
      1e-6, 50.0);
  for (const Real eps : {0.45, 0.6, 0.8, 0.9}) {
    // Gas and particles at rest in the mean: beta w / eps = (1 - eps)(rho_p - rho_g) g, the interstitial
    // slip w, so that per_solid w = eps (rho_p - rho_g) g (drag_regimes_test.cpp, the Ergun bed).
    const auto excess = [&](Real w) {
      return SyamlalOBrien{}.per_solid(state(eps, w)) * w - eps * (kRhoP - kRhoG) * kG;
    };
    const Real w = bisect(excess, 1e-8, 50.0);
    INFO("eps " << eps);
    CHECK(w == Approx(SyamlalOBrien::terminal_velocity_ratio(eps, reynolds(w)) * vt).epsilon(1e-9));
  }
  // By hand: Re = 522 gives C_d = (0.63 + 4.8/sqrt(522))^2 = 0.706 and C_d Re^2 = 1.92e5 = 4/3 Ar: 5.41 m/s,
  // below the 6.27 m/s of Schiller & Naumann (drag_regimes_test.cpp), whose C_d is 0.525 there.
  CHECK(vt == Approx(5.41).epsilon(0.002));
}

TEST_CASE("Syamlal-O'Brien: one sphere feels Dalla Valle's drag, 23.04/24 of Stokes' when creeping",
          "[drag][syamlal_obrien]") {
  const Real volume = kPi * kD * kD * kD / 6.0;
  for (const Real slip : {1e-9, 0.01, 0.5, 3.0}) {
    const Real re = reynolds(slip);
    // F = C_d (pi d^2/4) rho v^2 / 2 = (pi/8) mu d v (C_d Re).
    const Real dalla_valle = kPi / 8.0 * kMu * kD * slip * SyamlalOBrien::dalla_valle_cd_re(re);
    CHECK(volume * SyamlalOBrien{}.per_solid(state(1.0, slip)) * slip == Approx(dalla_valle).epsilon(1e-12));
  }
  CHECK(SyamlalOBrien::dalla_valle_cd_re(0.0) / 24.0 == Approx(0.96));
  // Its Reynolds number is that of the slip alone: at eps = 0.5 the law sees rho d |u - v| / mu.
  CHECK(SyamlalOBrien::slip_reynolds(state(0.5, 1.0)) == Approx(reynolds(1.0)).epsilon(1e-14));
}
