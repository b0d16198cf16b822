#include <catch2/catch.hpp>

#include "studies/analysis/critical_ratio.hpp"

using namespace cfddem::analysis;

TEST_CASE("the seed's PCM sweep brackets 3.82 +- 0.02", "[analysis]") {
  // Unsorted on purpose; PCM unstable up to 3.80, stable from 3.84 on.
  const auto c = critical_ratio({{7.41, true}, {2.38, false}, {3.84, true}, {1.63, false}, {3.80, false}, {5.0, true}});
  REQUIRE(c.found);
  CHECK(c.value == Approx(3.82));
  CHECK(c.uncertainty == Approx(0.02));
  CHECK(c.last_failing == 3.80);
  CHECK(c.first_passing == 3.84);
  CHECK(c.note.empty());
}

TEST_CASE("no crossing, or a crossing that is not monotone, is said so", "[analysis]") {
  CHECK_FALSE(critical_ratio({{1, true}, {2, true}}).found);
  CHECK_THAT(critical_ratio({{1, true}, {2, true}}).note, Catch::Matchers::Contains("below 1"));
  CHECK_FALSE(critical_ratio({{1, true}, {2, false}}).found);
  CHECK_THAT(critical_ratio({{1, true}, {2, false}}).note, Catch::Matchers::Contains("largest ratio swept (2) fails"));
  const auto wobbly = critical_ratio({{1, true}, {2, false}, {3, true}, {4, true}});
  CHECK(wobbly.found);
  CHECK(wobbly.value == 2.5);
  CHECK_THAT(wobbly.note, Catch::Matchers::Contains("not monotone"));
  CHECK_THROWS_AS(critical_ratio({{2, true}, {2, false}}), std::invalid_argument);
  CHECK_FALSE(critical_ratio({{2, true}}).found);
}

TEST_CASE("chi compares the PCM peak pressure with the exact one", "[analysis]") {
  CHECK(chi(2491.0, 900.0) == Approx(2.7678).epsilon(1e-4));
  CHECK_THROWS_AS(chi(1.0, 0.0), std::invalid_argument);
}
