// The pour `cfddem settle` fits to any bed: the reference bed's pour exactly for its particles, the
// same proportions for others, taller only when needed, and the largest count a box holds when not.
#include <catch2/catch.hpp>

#include <cmath>

#include "solver/core/input_error.hpp"
#include "solver/dem/poured_bed.hpp"

using namespace cfddem::dem;
using Catch::Matchers::Contains;

TEST_CASE("the fitted pour of the reference particles is the reference pour", "[dem][pour]") {
  const PourSpec reference;
  const PourSpec fitted = fitted_pour(reference.count, reference.radius, reference.density, reference.box_lo,
                                      reference.box_hi, reference.seed);
  CHECK(fitted.spacing == reference.spacing);
  CHECK(fitted.jitter == reference.jitter);
  CHECK(fitted.fill_height == reference.fill_height);
  CHECK(fitted.speed == reference.speed);
  const Particles a = poured_bed(reference), b = poured_bed(fitted);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a.position[i] == b.position[i]);
  // By hand: 45 x 4 sites per layer (room 88.0 and 6.05 mm at 2 mm), 100 layers up to 0.2 m.
  CHECK(pour_sites(reference) == 45 * 4 * 100);
}

TEST_CASE("a fitted pour scales with the diameter and rises only as far as it must", "[dem][pour]") {
  const Vec3 lo = Vec3::Zero(), hi{0.04, 0.02, 0.1};
  const Real radius = 1e-3;  // d = 2 mm: spacing 2.589 mm, jitter 0.259 mm
  const PourSpec low = fitted_pour(100, radius, 2500, lo, hi, 3);
  CHECK(low.spacing == Approx(2.0e-3 * 2.0 / 1.545).epsilon(1e-12));
  CHECK(low.jitter == Approx(0.2e-3 * 2.0 / 1.545).epsilon(1e-12));
  CHECK(low.fill_height == Approx(0.04));  // 0.4 of the box height holds them
  CHECK(pour_sites(low) >= 100);
  // 15 x 7 sites per layer; 3990 sites fill the whole 0.1 m (by hand: floor(room/spacing) + 1 per axis).
  const PourSpec tall = fitted_pour(3000, radius, 2500, lo, hi, 3);
  CHECK(tall.fill_height > 0.04);
  CHECK(tall.fill_height <= 0.1);
  CHECK(pour_sites(tall) >= 3000);
  PourSpec one_layer_less = tall;
  one_layer_less.fill_height -= tall.spacing;
  CHECK(pour_sites(one_layer_less) < 3000);  // the lowest pour that holds them
  const Particles bed = poured_bed(tall);
  CHECK(bed.size() == 3000);
  for (std::size_t i = 0; i < bed.size(); ++i) CHECK(bed.position[i][2] + radius < tall.fill_height + tall.jitter);
  CHECK_THROWS_WITH(fitted_pour(100000, radius, 2500, lo, hi, 3),
                    Contains("holds at most 3990 spheres of 2 mm"));
}

TEST_CASE("a pour of mixed sizes puts each radius at its particle, the positions those of one size", "[dem][pour]") {
  const Vec3 lo = Vec3::Zero(), hi{0.04, 0.02, 0.1};
  PourSpec mono = fitted_pour(200, 1e-3, 2500, lo, hi, 5);
  PourSpec mixed = mono;
  for (int k = 0; k < mixed.count; ++k) mixed.radii.push_back(k % 3 == 0 ? 0.5e-3 : 1e-3);
  const Particles a = poured_bed(mono), b = poured_bed(mixed);
  REQUIRE(b.size() == 200);
  for (std::size_t i = 0; i < b.size(); ++i) {
    CHECK(b.position[i] == a.position[i]);  // the lattice and its jitter do not depend on the sizes
    CHECK(b.radius[i] == mixed.radii[i]);
    CHECK(b.mass[i] == Approx(2500 * 4.0 / 3.0 * M_PI * std::pow(mixed.radii[i], 3)).epsilon(1e-14));
  }
  PourSpec too_big = mixed;
  too_big.radii[7] = 1.1e-3;  // larger than the radius the lattice is spaced for
  CHECK_THROWS_WITH(poured_bed(too_big), Contains("radii") && Contains("at most radius"));
  PourSpec short_list = mixed;
  short_list.radii.pop_back();
  CHECK_THROWS_WITH(poured_bed(short_list), Contains("must be one per particle (200)"));
}
