#include <catch2/catch.hpp>

#include "studies/refmap/verdict.hpp"

using namespace cfddem::refmap;

TEST_CASE("Eq. 19: methods by region", "[refmap][verdict]") {
  const auto both = classify({5.0, 30.0});
  CHECK(both.region == Region::ideal);
  CHECK(both.methods == std::vector<Method>{Method::analytical, Method::pcm});
  const auto exact_only = classify({2.0, 30.0});
  CHECK(exact_only.region == Region::ideal);
  CHECK(exact_only.methods == std::vector<Method>{Method::analytical});
  const auto coarse = classify({5.0, 10.0});
  CHECK(coarse.region == Region::questionable);
  CHECK(coarse.methods.empty());
  REQUIRE(coarse.reasons.size() == 1);
  CHECK_THAT(coarse.reasons[0], Catch::Matchers::Contains("S_d/S_c"));
  const auto both_fail = classify({1.0, 10.0});
  CHECK(both_fail.reasons.size() == 2);
}

TEST_CASE("boundaries belong to the white region (>= in Eq. 19)", "[refmap][verdict]") {
  CHECK(classify({1.63, 19.3}).region == Region::ideal);
  CHECK(classify({3.82, 19.3}).methods.size() == 2);
  CHECK(classify({std::nextafter(1.63, 0.0), 50.0}).region == Region::questionable);
  CHECK(classify({5.0, std::nextafter(19.3, 0.0)}).region == Region::questionable);
  CHECK(classify({std::nextafter(3.82, 0.0), 50.0}).methods.size() == 1);
}

TEST_CASE("margins are relative distances, flagged inside the error bands", "[refmap][verdict]") {
  const auto v = classify({1.68, 40.0});
  REQUIRE(v.margins.size() == 3);
  CHECK(v.margins[0].name == "lower_limit");
  CHECK(v.margins[0].relative == Approx(1.68 / 1.63 - 1.0));
  CHECK(v.margins[0].in_band);  // 1.68 - 1.63 = 0.05 <= 0.07
  CHECK(v.margins[1].relative == Approx(40.0 / 19.3 - 1.0));
  CHECK_FALSE(v.margins[1].in_band);
  CHECK_FALSE(v.margins[2].satisfied);
  CHECK(v.near_boundary());
  CHECK_FALSE(classify({1.71, 40.0}).near_boundary());
  CHECK(classify({5.0, 18.38}).margins[1].in_band);
  CHECK_FALSE(classify({5.0, 18.37}).margins[1].in_band);
  CHECK(classify({3.80, 40.0}).margins[2].in_band);
}

TEST_CASE("rounding to the seed's two decimals is half away from zero", "[refmap][verdict]") {
  CHECK(rounded({1.625, 18.466}, 2).cell_to_particle == Approx(1.63));
  CHECK(rounded({1.625, 18.466}, 2).domain_to_cell == Approx(18.47));
  CHECK(in_white_region(rounded({1.625, 40.0}, 2)));
  CHECK_FALSE(in_white_region({1.625, 40.0}));
}

TEST_CASE("relaxed thresholds sit at the permissive band edges", "[refmap][verdict]") {
  const auto r = relaxed(kSeedThresholds);
  CHECK(r.lower.value == Approx(1.56));
  CHECK(r.domain_resolution.value == Approx(18.38));
  CHECK(r.pcm.value == Approx(3.80));
  CHECK(in_white_region({1.57, 18.4}, r));
  CHECK_FALSE(in_white_region({1.57, 18.4}));
}
