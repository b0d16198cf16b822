// The term audit's statistics, ratios and verdicts (reports/findings/term_audit_findings.hpp).
#include <catch2/catch.hpp>

#include <cmath>

#include "reports/findings/term_audit_findings.hpp"

using namespace cfddem::findings;
using Catch::Matchers::Contains;

namespace {
TrackedTerms bubbling_bed() {
  TrackedTerms t;
  t.drag = {0.9, 2.0};
  t.pressure_gradient = {0.5, 1.5};
  t.viscous_stress = {1e-4, 3e-4};
  t.tangential_torque = {0.2, 0.8};
  t.rolling_torque_per_mu = {1.0, 3.0};  // so mu_r 0.013, 0.065, 0.13 give 0.065, 0.325, 0.65 of tangential
  return t;
}
}  // namespace

TEST_CASE("term statistics are the mean and max of the magnitudes, NaN without samples", "[findings][term_audit]") {
  const auto s = term_statistics({1.0, 4.0, 2.5});
  CHECK(s.mean == Approx(2.5));
  CHECK(s.max == 4.0);
  CHECK(std::isnan(term_statistics({}).mean));
}

TEST_CASE("a term below 1 % of what it is compared to can be dropped, otherwise kept", "[findings][term_audit]") {
  const auto small = verdict("viscous-stress force", "drag", 1.1e-4);
  CHECK(small.droppable);
  CHECK(small.line == "the viscous-stress force is 1.1e-04 of drag: the scene can drop it");
  const auto large = verdict("rolling-resistance torque at mu_r 0.13", "the tangential torque", 0.65);
  CHECK_FALSE(large.droppable);
  CHECK_THAT(large.line, Contains("keep it"));
  CHECK_FALSE(verdict("x", "y", kDroppableRatio).droppable);  // the threshold itself is kept
  const auto unknown = verdict("viscous-stress force", "drag", std::nan(""));
  CHECK_FALSE(unknown.droppable);
  CHECK_THAT(unknown.line, Contains("cannot be compared"));
}

TEST_CASE("the audit compares viscous stress with drag and pressure gradient, rolling torque at three mu_r",
          "[findings][term_audit]") {
  const auto v = audit_verdicts(bubbling_bed());
  REQUIRE(v.size() == 5);
  CHECK(v[0].ratio == Approx(1e-4 / 0.9));
  CHECK(v[0].droppable);
  CHECK(v[1].against == "the pressure-gradient force");
  CHECK(v[1].ratio == Approx(2e-4));
  CHECK(v[1].droppable);
  CHECK(v[2].ratio == Approx(0.013 / 0.2));  // linear in mu_r
  CHECK(v[3].ratio == Approx(0.065 / 0.2));
  CHECK(v[4].ratio == Approx(0.13 / 0.2));
  CHECK_FALSE(v[2].droppable);
  CHECK_THAT(v[4].term, Contains("mu_r 0.13"));
}

TEST_CASE("without tangential torque in the window the rolling torque cannot be judged", "[findings][term_audit]") {
  auto t = bubbling_bed();
  t.tangential_torque = {0.0, 0.0};
  const auto v = audit_verdicts(t);
  CHECK(std::isnan(v[2].ratio));
  CHECK_FALSE(v[2].droppable);
  t.rolling_torque_per_mu = {1e-4, 2e-4};
  t.tangential_torque = {0.5, 1.0};
  CHECK(audit_verdicts(t)[4].droppable);  // 0.13 * 1e-4 / 0.5
}
