// The laws fitted to resolved simulations of fixed arrays: Beetstra et al. (2007) and Tang et al. (2015)
// (lattice Boltzmann and immersed boundaries, van der Hoef's normalisation), Hill, Koch & Ladd (2001) as
// blended by Benyahia et al. (2006), and Tenneti et al. (2011) (PR-DNS; both normalise the total force).
// Checked against the closed forms they must meet (Stokes, Oseen, Schiller-Naumann, Carman-Kozeny), the
// continuity the blend was built for, and against each other where their simulations overlap.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/drag/drag_law.hpp"

using namespace cfddem::drag;

namespace {
constexpr Real kRhoG = 1.125, kMu = 1.8e-5, kD = 1.545e-3;
// The slip at which a law sees the particle Reynolds number re = rho eps |u - v| d / mu.
SlipState at_reynolds(Real eps, Real re) { return {eps, re * kMu / (kRhoG * kD * eps), kD, kRhoG, kMu}; }
Real viscous() { return kMu / (kD * kD); }
// beta/(1 - eps) of Carman-Kozeny (the viscous Ergun term with 180 for 150).
Real carman_kozeny(Real eps) { return 180.0 * (1.0 - eps) / eps * viscous(); }
}  // namespace

TEST_CASE("Koch-Hill: Oseen's drag for one sphere, Carman-Kozeny for a dense creeping bed", "[drag][koch_hill]") {
  // Oseen (1910): F = 1 + 3/16 Re_d, written in Koch & Hill's Re = Re_d/2 as 1 + 3/8 Re; at phi = 1e-4
  // it holds up to Re_d = 2 (F_2 - 1)/(3/8 - F_3) = 0.1241 (by hand from the fits).
  const Real dilute = 1.0 - 1e-4;
  REQUIRE(2.0 * KochHill::dilute_transition(KochHill::fits(1e-4)) == Approx(0.1241).epsilon(1e-3));
  for (const Real re : {1e-6, 0.05, 0.12}) {
    CHECK(KochHill{}.per_solid(at_reynolds(dilute, re)) ==
          Approx(18.0 * viscous() * dilute * dilute * (1.0 + 3.0 / 16.0 * re)).epsilon(1e-12));
  }
  // At phi = 0 exactly the Oseen branch has no length (F_2 = 1): F = 1 + F_3 Re, as published.
  CHECK(KochHill::dimensionless(1.0, 0.1) == Approx(1.0 + 0.03667 * 0.1).epsilon(1e-12));
  for (const Real eps : {0.4, 0.5, 0.6}) {
    CHECK(KochHill{}.per_solid(at_reynolds(eps, 1e-9)) == Approx(carman_kozeny(eps)).epsilon(1e-8));
  }
}

TEST_CASE("Koch-Hill: the blend is continuous in Re at both transitions", "[drag][koch_hill]") {
  for (const Real phi : {0.005, 0.05, 0.2, 0.35, 0.5}) {
    const auto f = KochHill::fits(phi);
    const Real re = phi <= 0.01 ? KochHill::dilute_transition(f) : KochHill::dense_transition(f);
    INFO("phi " << phi << " Re " << re);
    REQUIRE(re > 0.0);
    const Real below = KochHill::dimensionless(1.0 - phi, re * (1.0 - 1e-12));
    const Real above = KochHill::dimensionless(1.0 - phi, re * (1.0 + 1e-12));
    CHECK(above == Approx(below).epsilon(1e-9));
    // The inertial branch is F_2 + F_3 Re past the transition.
    CHECK(KochHill::dimensionless(1.0 - phi, 2.0 * re) == Approx(f.f2 + f.f3 * 2.0 * re).epsilon(1e-12));
  }
  // F_0 and F_2 meet Carman-Kozeny at phi = 0.4, as the weight w = 1 there.
  const auto f = KochHill::fits(0.4 - 1e-12);
  CHECK(f.f0 == Approx(KochHill::carman_kozeny(0.4)).epsilon(1e-9));
  CHECK(f.f2 == Approx(KochHill::carman_kozeny(0.4)).epsilon(1e-9));
}

TEST_CASE("Tenneti-Garg-Subramaniam: Schiller-Naumann for one sphere at every Re", "[drag][tenneti_garg_subramaniam]") {
  for (const Real re : {1e-6, 1.0, 100.0, 800.0, 3000.0}) {
    CHECK(TennetiGargSubramaniam{}.per_solid(at_reynolds(1.0, re)) ==
          Approx(WenYu{}.per_solid(at_reynolds(1.0, re))).epsilon(1e-12));
  }
  // Each of its terms at phi = 0.3, Re = 50 (Eq. of the abstract, term by term).
  const Real phi = 0.3, eps = 0.7, re = 50.0;
  const Real isolated = (1.0 + 0.15 * std::pow(re, 0.687)) / std::pow(eps, 3);
  const Real stokes = 5.81 * phi / std::pow(eps, 3) + 0.48 * std::pow(phi, 1.0 / 3.0) / std::pow(eps, 4);
  const Real inertial = std::pow(phi, 3) * re * (0.95 + 0.61 * std::pow(phi, 3) / (eps * eps));
  CHECK(TennetiGargSubramaniam::dimensionless(eps, re) == Approx(isolated + stokes + inertial).epsilon(1e-13));
}

TEST_CASE("Tang: van der Hoef's Stokes-flow drag, Beetstra's low-Re limit", "[drag][tang]") {
  for (const Real eps : {0.4, 0.6, 0.9}) {
    CHECK(Tang::dimensionless(eps, 0.0) == Beetstra::dimensionless(eps, 0.0));
    // The inertial part grows as Re^0.657 at first: 0.169 eps + 0.0644/eps^4 its prefactor.
    const Real re = 1e-12;  // the linear term is Re^0.343 = 8e-5 of the first
    CHECK((Tang::dimensionless(eps, re) - Tang::dimensionless(eps, 0.0)) / std::pow(re, 0.657) ==
          Approx(0.169 * eps + 0.0644 / std::pow(eps, 4)).epsilon(1e-4));
  }
}

TEST_CASE("four sets of resolved simulations agree where they overlap", "[drag][resolved]") {
  // beta/(1 - eps) of Beetstra, Tang, Tenneti and Koch-Hill, 0.3 <= phi <= 0.6 in Stokes flow: measured
  // spread 1.07-1.10. A slip of the normalisation (a factor eps, total force for drag) moves one law by
  // 1/eps >= 1.43 there, far outside.
  const auto spread = [](Real eps, Real re) {
    const std::vector<Real> v = {Beetstra{}.per_solid(at_reynolds(eps, re)), Tang{}.per_solid(at_reynolds(eps, re)),
                                 TennetiGargSubramaniam{}.per_solid(at_reynolds(eps, re)),
                                 KochHill{}.per_solid(at_reynolds(eps, re))};
    return *std::max_element(v.begin(), v.end()) / *std::min_element(v.begin(), v.end());
  };
  for (const Real phi : {0.3, 0.4, 0.5, 0.6}) {
    INFO("phi " << phi);
    CHECK(spread(1.0 - phi, 1e-6) < 1.12);
  }
  // With inertia they part as published (Beetstra's grows fastest): measured spread 1.15-1.22 at Re = 10
  // and 50 for 0.1 <= phi <= 0.5; a wrong exponent of an inertial term gives factors of several.
  for (const Real re : {10.0, 50.0}) {
    for (const Real phi : {0.1, 0.2, 0.3, 0.4, 0.5}) {
      INFO("phi " << phi << " Re " << re);
      CHECK(spread(1.0 - phi, re) < 1.25);
    }
  }
}
