// An adaptive profile's "until": parsed with named errors, read from an analysis exactly.
#include <catch2/catch.hpp>

#include <cmath>

#include "solver/core/input_error.hpp"
#include "studies/analysis/precision_targets.hpp"

using namespace cfddem::analysis;
using nlohmann::json;
using Catch::Matchers::Contains;

TEST_CASE("precision targets are COLUMN.STATISTIC: relative half-width", "[analysis][targets]") {
  const auto t = parse_precision_targets(json{{"pressure_z45mm.sd", 0.075}, {"p.x.mean", 0.02}, {"v.q995", 1.0}}, "until");
  REQUIRE(t.size() == 3);
  CHECK(t[0].key == "p.x.mean");  // a column name may hold dots: the statistic follows the last
  CHECK(t[0].column == "p.x");
  CHECK(t[0].statistic == TargetStatistic::mean);
  CHECK(t[1].column == "pressure_z45mm");
  CHECK(t[1].statistic == TargetStatistic::sd);
  CHECK(t[1].relative_half_width == 0.075);
  CHECK(t[2].statistic == TargetStatistic::q995);
  CHECK_THROWS_WITH(parse_precision_targets(json::object(), "profiles.a.until"), Contains("profiles.a.until"));
  CHECK_THROWS_WITH(parse_precision_targets(json{{"sd", 0.1}}, "until"), Contains("until.sd") && Contains("COLUMN.STATISTIC"));
  CHECK_THROWS_WITH(parse_precision_targets(json{{"p.median", 0.1}}, "until"), Contains("mean, sd, frequency, q995"));
  CHECK_THROWS_WITH(parse_precision_targets(json{{"p.sd", 0.0}}, "until"), Contains("until.p.sd") && Contains("(0, 1]"));
  CHECK_THROWS_WITH(parse_precision_targets(json{{"p.sd", 1.5}}, "until"), Contains("(0, 1]"));
  CHECK_THROWS_WITH(parse_precision_targets(json{{"p.sd", "tight"}}, "until"), Contains("(0, 1]"));
}

TEST_CASE("a target is met when its interval's relative half-width is at most the accepted one", "[analysis][targets]") {
  SeriesAnalysis a;
  ColumnStatistics p;
  p.name = "p";
  // 100 independent samples: t_{0.975, 99} = 1.984, so half-widths 1.984 x SE.
  p.mean = {200.0, 1.0, 100.0};
  p.standard_deviation = {50.0, 5.0, 100.0};
  p.frequency = cfddem::signal::FrequencyEstimate{{2.0, 0.1, 4.0}, 0.5, {1.9, 2.0, 2.1, 2.0}};
  p.high_quantile = cfddem::signal::QuantileEstimate{0.995, 400.0, 360.0, 460.0, 0.95, 10, 200};
  a.columns.push_back(p);
  const auto readings =
      read_targets(a, parse_precision_targets(json{{"p.mean", 0.01}, {"p.sd", 0.1}, {"p.frequency", 0.1},
                                                   {"p.q995", 0.1}, {"missing.mean", 0.5}},
                                              "until"));
  REQUIRE(readings.size() == 5);
  // In the keys' order: missing.mean, p.frequency, p.mean, p.q995, p.sd.
  CHECK(readings[0].target.key == "missing.mean");
  CHECK_FALSE(readings[0].available);
  CHECK_FALSE(readings[0].met);
  // frequency: 3 degrees of freedom, t = 3.182: 0.318 / 2 = 15.9 % > 10 %.
  CHECK(readings[1].relative == Approx(0.1 * 3.182 / 2.0).epsilon(2e-3));
  CHECK_FALSE(readings[1].met);
  CHECK(readings[2].relative == Approx(1.984 / 200.0).epsilon(2e-3));  // 0.99 % <= 1 %
  CHECK(readings[2].met);
  CHECK(readings[3].relative == Approx(50.0 / 400.0).epsilon(1e-12));  // (460 - 360)/2 / 400
  CHECK_FALSE(readings[3].met);
  CHECK(readings[4].relative == Approx(5.0 * 1.984 / 50.0).epsilon(2e-3));  // 19.8 % > 10 %
  CHECK_FALSE(all_met(readings));
  const json j = to_json(readings);
  CHECK(j[0]["value"].is_null());
  CHECK(j[2]["met"] == true);
}
