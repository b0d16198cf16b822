// Figures of solver/README.md section 8 recovered from the drag laws by force balances.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "solver/drag/drag_law.hpp"

using namespace cfddem::drag;

namespace {
constexpr Real kRhoG = 1.125, kMu = 1.8e-5, kD = 1.545e-3, kRhoP = 1150.0, kG = 9.81;

Real bisect(const std::function<Real(Real)>& f, Real lo, Real hi) {
  for (int i = 0; i < 200; ++i) {
    const Real mid = 0.5 * (lo + hi);
    (f(lo) < 0) == (f(mid) < 0) ? lo = mid : hi = mid;
  }
  return 0.5 * (lo + hi);
}

Real archimedes() { return kRhoG * (kRhoP - kRhoG) * kG * kD * kD * kD / (kMu * kMu); }
}  // namespace

TEST_CASE("terminal velocity of one reference particle: force balance = C_d Re^2 = 4/3 Ar", "[drag][terminal]") {
  // Weight less buoyancy per particle volume balances per_solid(v) v (the drag per volume).
  const auto excess = [](Real v) { return WenYu{}.per_solid({1.0, v, kD, kRhoG, kMu}) * v - (kRhoP - kRhoG) * kG; };
  const Real vt = bisect(excess, 1e-6, 50.0);
  // Independent classical form: C_d Re^2 = (4/3) Ar with Re = rho v d / mu.
  const Real re = kRhoG * vt * kD / kMu;
  CHECK(schiller_naumann_cd_re(re) * re == Approx(4.0 / 3.0 * archimedes()).epsilon(1e-9));
  // By hand: Re = 605 gives C_d = 0.525 and C_d Re^2 = 1.92e5 = 4/3 Ar, so v_t = 6.27 m/s, well above
  // the 2.3 m/s of the fastest reference scene: no particle is carried out of the bed.
  CHECK(vt == Approx(6.27).epsilon(0.01));
}

TEST_CASE("minimum fluidisation with Ergun at eps_mf = 0.46 is the 0.72 m/s of the Ergun equation", "[drag][umf]") {
  const Real eps = 0.46;
  // Bed weight per volume (1 - eps)(rho_p - rho_g) g balances the drag beta u / eps, u = U / eps.
  const auto excess = [&](Real U) {
    return beta(Ergun{}, {eps, U / eps, kD, kRhoG, kMu}) * U / (eps * eps) - (1 - eps) * (kRhoP - kRhoG) * kG;
  };
  const Real umf = bisect(excess, 1e-4, 10.0);
  // Ergun (1952) at incipient fluidisation: 1.75/eps^3 Re^2 + 150 (1-eps)/eps^3 Re = Ar.
  const Real a = 1.75 / std::pow(eps, 3), b = 150.0 * (1 - eps) / std::pow(eps, 3);
  const Real re = (-b + std::sqrt(b * b + 4 * a * archimedes())) / (2 * a);
  CHECK(umf == Approx(re * kMu / (kRhoG * kD)).epsilon(1e-9));
  CHECK(umf == Approx(0.74).epsilon(0.04));  // seed: U_mf = 0.74 m/s reported
}
