#include <catch2/catch.hpp>

#include <cmath>

#include "solver/core/input_error.hpp"
#include "solver/drag/drag_law.hpp"

using namespace cfddem::drag;

namespace {
// Reference gas and particles (seed Table 2).
constexpr Real kRhoG = 1.125, kMu = 1.8e-5, kD = 1.545e-3;
constexpr Real kPi = 3.14159265358979323846;
SlipState state(Real eps, Real slip, Real d = kD) { return {eps, slip, d, kRhoG, kMu}; }
Real volume(Real d) { return kPi * d * d * d / 6.0; }

// Ergun (1952): pressure gradient through a fixed bed at superficial velocity U.
Real ergun_pressure_gradient(Real eps, Real U) {
  return 150.0 * kMu * U * (1 - eps) * (1 - eps) / (eps * eps * eps * kD * kD) +
         1.75 * kRhoG * U * U * (1 - eps) / (eps * eps * eps * kD);
}
}  // namespace

TEST_CASE("a fixed bed with the Ergun law has exactly Ergun's pressure drop", "[drag][ergun]") {
  for (const Real eps : {0.36, 0.42, 0.5, 0.65, 0.8}) {
    for (const Real U : {0.01, 0.3, 0.9, 2.3}) {
      // Force balance on the gas per unit bed volume: -dp/dz = beta u / eps with u = U / eps.
      const Real u = U / eps;
      const Real b = beta(Ergun{}, state(eps, u));
      CHECK(b * u / eps == Approx(ergun_pressure_gradient(eps, U)).epsilon(1e-12));
    }
  }
}

TEST_CASE("Stokes limit: an isolated sphere in creeping flow", "[drag][stokes]") {
  const Real d = 10e-6, slip = 1e-8;  // Re ~ 6e-9: corrections of order Re^0.687 and Re^0.5 below 1e-4
  const Real stokes = 3.0 * kPi * kMu * d;
  const auto force_per_slip = [&](const auto& law) { return volume(d) * law.per_solid(state(1.0, slip, d)); };
  CHECK(force_per_slip(WenYu{}) == Approx(stokes).epsilon(1e-4));
  CHECK(force_per_slip(Gidaspow{}) == Approx(stokes).epsilon(1e-4));
  CHECK(force_per_slip(Beetstra{}) == Approx(stokes).epsilon(1e-4));
  CHECK(force_per_slip(KochHill{}) == Approx(stokes).epsilon(1e-4));
  CHECK(force_per_slip(TennetiGargSubramaniam{}) == Approx(stokes).epsilon(1e-4));
  CHECK(force_per_slip(Tang{}) == Approx(stokes).epsilon(1e-4));
  CHECK(force_per_slip(SyamlalOBrien{}) == Approx(stokes * 23.04 / 24.0).epsilon(1e-4));  // Dalla Valle, as Di Felice
  // Di Felice's C_d0 = (0.63 + 4.8/sqrt(Re))^2 tends to 23.04/Re, not 24/Re.
  CHECK(force_per_slip(DiFelice{}) == Approx(stokes * 23.04 / 24.0).epsilon(1e-4));
  CHECK(force_per_slip(Ergun{}) == Approx(1.75 * kRhoG * slip / d * volume(d)));  // viscous term vanishes at eps = 1
}

TEST_CASE("Gidaspow switches from Ergun to Wen-Yu at eps = 0.8, discontinuously as published", "[drag][gidaspow]") {
  const Real slip = 1.0;
  const Real below = Gidaspow{}.per_solid(state(0.8, slip));
  const Real above = Gidaspow{}.per_solid(state(std::nextafter(0.8, 1.0), slip));
  CHECK(below == Ergun{}.per_solid(state(0.8, slip)));
  CHECK(above == Approx(WenYu{}.per_solid(state(0.8, slip))).epsilon(1e-12));
  CHECK(std::abs(above / below - 1.0) > 0.05);  // the published jump
  CHECK(Gidaspow{}.per_solid(state(0.5, slip)) == Ergun{}.per_solid(state(0.5, slip)));
  CHECK(Gidaspow{}.per_solid(state(0.95, slip)) == WenYu{}.per_solid(state(0.95, slip)));
}

TEST_CASE("Eq. 9 with its branches in the corrected order", "[drag][errata]") {
  CHECK(schiller_naumann_cd_re(0.0) == 24.0);
  CHECK(schiller_naumann_cd_re(1.0) == Approx(24.0 * 1.15));
  CHECK(schiller_naumann_cd_re(2000.0) / 2000.0 == Approx(0.44));
  CHECK(schiller_naumann_cd_re(1000.0) / 1000.0 == Approx(0.024 * (1 + 0.15 * std::pow(1000.0, 0.687))));
  // Nearly continuous at the switch (0.438 vs 0.44): the swapped print would jump by 50x.
  CHECK(schiller_naumann_cd_re(1000.0) / 1000.0 == Approx(0.44).epsilon(0.01));
}

TEST_CASE("every law is non-negative, finite and grows with slip", "[drag][properties]") {
  const DragLaw laws[] = {Gidaspow{}, WenYu{}, Ergun{}, DiFelice{}, Beetstra{}, SyamlalOBrien{}, KochHill{}, TennetiGargSubramaniam{}, Tang{}};
  for (const auto& law : laws) {
    std::visit(
        [](const auto& l) {
          INFO(l.name);
          for (Real eps = 0.30; eps <= 1.0 + 1e-12; eps += 0.05) {
            Real previous = -1.0;
            for (Real slip : {0.0, 1e-6, 1e-3, 0.01, 0.1, 0.5, 1.0, 3.0, 10.0, 50.0}) {
              const Real c = l.per_solid(state(std::min(eps, Real(1.0)), slip));
              CHECK(std::isfinite(c));
              CHECK(c >= 0.0);
              if (l.name != std::string_view("di_felice")) CHECK(c * slip >= previous);  // force grows with slip
              previous = c * slip;
            }
          }
        },
        law);
  }
}

TEST_CASE("laws are chosen by name", "[drag][bad-input]") {
  CHECK(name_of(drag_law_from_name("beetstra", "coupling.drag")) == "beetstra");
  CHECK(std::holds_alternative<Gidaspow>(drag_law_from_name("gidaspow", "coupling.drag")));
  CHECK_THROWS_WITH(drag_law_from_name("stokes", "coupling.drag"),
                    Catch::Matchers::Contains("coupling.drag: 'stokes' must be one of gidaspow, wen_yu"));
}

TEST_CASE("Di Felice's exponent dips from 3.7 to 3.05 at Re = 10^1.5", "[drag][di_felice]") {
  CHECK(DiFelice::exponent(0.0) == 3.7);
  CHECK(DiFelice::exponent(std::pow(10.0, 1.5)) == Approx(3.05).epsilon(1e-12));
  CHECK(DiFelice::exponent(1e-6) == Approx(3.7).epsilon(1e-6));
  CHECK(DiFelice::exponent(1e9) == Approx(3.7).epsilon(1e-6));  // symmetric in log10 Re about 1.5
  // The voidage factor of the force is eps^(2 - chi) (Di Felice 1994, Eq. 12 with U_s = eps u).
  const Real re_target = std::pow(10.0, 1.5), eps = 0.6;
  const Real slip = re_target * kMu / (kRhoG * kD * eps);
  const Real dilute = DiFelice{}.per_solid(state(1.0, slip * eps));  // same Re at eps = 1
  CHECK(DiFelice{}.per_solid(state(eps, slip)) / dilute == Approx(std::pow(eps, 1.0 - 3.05)).epsilon(1e-9));
}

TEST_CASE("Beetstra's F: the low-Re limit of van der Hoef et al. (2005) and its inertial growth", "[drag][beetstra]") {
  for (const Real eps : {0.4, 0.6, 0.9}) {
    const Real phi = 1 - eps;
    CHECK(Beetstra::dimensionless(eps, 0.0) ==
          Approx(10 * phi / (eps * eps) + eps * eps * (1 + 1.5 * std::sqrt(phi))).epsilon(1e-14));
    CHECK(Beetstra::dimensionless(eps, 100.0) > Beetstra::dimensionless(eps, 1.0));
  }
  CHECK(Beetstra::dimensionless(1.0, 0.0) == 1.0);
}
