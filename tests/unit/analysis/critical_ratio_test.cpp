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

TEST_CASE("undecided sweep points widen the bracket and are listed, never forced", "[analysis][critical][equivalence]") {
  using V = Verdict;
  // Fails to 2.38, undecided at 3.0 and 3.5, passes from 3.82: the critical ratio lies in [2.38, 3.82].
  const auto c = critical_ratio({{2.38, V::fail}, {3.0, V::undecided}, {3.5, V::undecided}, {3.82, V::pass}, {4.6, V::pass}});
  REQUIRE(c.found);
  CHECK(c.last_failing == 2.38);
  CHECK(c.first_passing == 3.82);
  CHECK(c.value == Approx(3.1));
  CHECK(c.uncertainty == Approx(0.72));
  CHECK(c.undecided == std::vector<double>{3.0, 3.5});
  // An undecided point inside the passing run ends the tail above it.
  const auto d = critical_ratio({{2.0, V::fail}, {3.0, V::pass}, {4.0, V::undecided}, {5.0, V::pass}});
  REQUIRE(d.found);
  CHECK(d.last_failing == 2.0);
  CHECK(d.first_passing == 5.0);
  // Nothing fails with confidence, or the top is undecided: not bracketed, and said so.
  const auto e = critical_ratio({{1.0, V::undecided}, {2.0, V::pass}});
  CHECK_FALSE(e.found);
  CHECK_THAT(e.note, Catch::Matchers::Contains("no ratio swept fails with confidence"));
  const auto f = critical_ratio({{1.0, V::fail}, {2.0, V::undecided}});
  CHECK_FALSE(f.found);
  CHECK_THAT(f.note, Catch::Matchers::Contains("largest ratio swept (2) is undecided"));
  CHECK_THAT(f.note, Catch::Matchers::Contains("the critical one is above 1, which fails"));
  // The lower bound is the largest failing ratio, even below undecided ones (campaign 4's sweep).
  const auto g = critical_ratio({{1.383, V::fail}, {1.642, V::undecided}, {1.753, V::undecided}, {1.2, V::fail}});
  CHECK_FALSE(g.found);
  CHECK_THAT(g.note, Catch::Matchers::EndsWith("the critical one is above 1.383, which fails"));
  CHECK(g.undecided == std::vector<double>{1.642, 1.753});
  // With nothing failing no bound is claimed.
  CHECK_THAT(e.note, !Catch::Matchers::Contains("above"));
}

TEST_CASE("an interval passes inside the band, fails outside it, is undecided across an edge", "[analysis][equivalence]") {
  const Interval band{0.75, 1.25};
  CHECK(equivalence_verdict({0.9, 1.1}, band) == Verdict::pass);
  CHECK(equivalence_verdict({1.3, 1.5}, band) == Verdict::fail);
  CHECK(equivalence_verdict({0.5, 0.7}, band) == Verdict::fail);
  CHECK(equivalence_verdict({1.2, 1.3}, band) == Verdict::undecided);
  CHECK(equivalence_verdict({0.5, 1.5}, band) == Verdict::undecided);  // too wide to tell
  CHECK(equivalence_verdict({1.0, 1.0}, band) == Verdict::pass);       // no uncertainty: a plain comparison
  CHECK(equivalence_verdict({NAN, NAN}, band) == Verdict::undecided);
  CHECK(both(Verdict::pass, Verdict::pass) == Verdict::pass);
  CHECK(both(Verdict::pass, Verdict::undecided) == Verdict::undecided);
  CHECK(both(Verdict::undecided, Verdict::fail) == Verdict::fail);
  // 100 +- 10 over 80 +- 6: 1.25 with relative half-width sqrt(0.1^2 + 0.075^2) = 0.125.
  const auto r = ratio_interval(100, 10, 80, 6);
  CHECK(r.lower == Approx(1.25 * 0.875));
  CHECK(r.upper == Approx(1.25 * 1.125));
  const auto exact = ratio_interval(100, NAN, 80, NAN);
  CHECK(exact.lower == exact.upper);
}
