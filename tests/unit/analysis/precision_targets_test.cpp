// An adaptive profile's "until": parsed with named errors, read from an analysis exactly.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "solver/core/input_error.hpp"
#include "studies/analysis/precision_targets.hpp"
#include "studies/signal/estimate.hpp"
#include "tests/unit/signal/ar1_signal.hpp"
#include "studies/signal/frequency_estimate.hpp"
#include "tests/unit/signal/bubbling_signal.hpp"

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

TEST_CASE("the window a target needs: the square-root rule, exactly", "[analysis][targets]") {
  const auto targets = parse_precision_targets(json{{"p.sd", 0.08}}, "until");
  TargetReading r{targets[0]};
  r.available = true;
  r.relative = 0.16;  // twice the accepted half-width: four times the window
  CHECK(window_needed(r, 5.0) == Approx(20.0).epsilon(1e-15));
  r.relative = 0.08 * std::sqrt(1.5);
  CHECK(window_needed(r, 8.0) == Approx(12.0).epsilon(1e-14));
  r.relative = 0.05;
  r.met = true;
  CHECK(window_needed(r, 8.0) == 8.0);  // met: the window it has
  r.available = false;
  CHECK(std::isinf(window_needed(r, 8.0)));
  // Five segments' frequency over 7 s: t(4) = 2.7764 (tables). To reach 10 % at 31 segments (t(30) =
  // 2.0423, 43.4 s) the reading must be 0.1 x t(4) / t(30) x sqrt(31 / 5) = 0.3385; the plain rule
  // would ask 7 x 3.385^2 = 80.2 s of the same reading. (The t's as core::student_t_quantile gives
  // them, within 2e-3 of the tables, so that 43.4 is the exact answer.)
  const auto frequency = parse_precision_targets(json{{"p.frequency", 0.10}}, "until");
  TargetReading f{frequency[0]};
  f.available = true;
  f.effective_samples = 5;
  const double t4 = cfddem::core::student_t_quantile(0.975, 4), t30 = cfddem::core::student_t_quantile(0.975, 30);
  CHECK(t4 == Approx(2.7764).epsilon(2e-3));
  CHECK(t30 == Approx(2.0423).epsilon(2e-3));
  f.relative = 0.1 * t4 / t30 * std::sqrt(31.0 / 5.0);
  CHECK(window_needed(f, 7.0) == Approx(43.4).epsilon(1e-9));
  f.effective_samples = 0;
  CHECK(window_needed(f, 7.0) == Approx(7.0 * std::pow(f.relative / 0.1, 2)).epsilon(1e-14));
}

using cfddem::test::ar1;

TEST_CASE("the window a target needs: a run that far meets its target, over many seeds", "[analysis][targets]") {
  // AR(1) with phi 0.95 (tau_int 39 samples) about 10, SD and mean read over 4,000 samples (both
  // unmet), projected to a 5 % and a 3 % target, then read again from new series of the projected
  // length: the projection comes from one noisy reading, so the half-width reached scatters about
  // the target; its median over 200 seeds must be the target's within 10 %, and the share of runs
  // that reach their target about a half (neither rule biased far to one side).
  const auto targets = parse_precision_targets(json{{"p.sd", 0.05}, {"p.mean", 0.03}}, "until");
  std::mt19937_64 rng(20261224);
  std::vector<double> reached_sd, reached_mean;
  for (int seed = 0; seed < 200; ++seed) {
    const auto first = ar1(0.95, 4000, rng, 10.0);
    const auto sd = cfddem::signal::standard_deviation_with_uncertainty(first);
    const auto mean = cfddem::signal::mean_with_uncertainty(first);
    TargetReading rs{targets[1]}, rm{targets[0]};
    rs.available = rm.available = true;
    rs.relative = sd.half_width() / sd.value;
    rm.relative = mean.half_width() / mean.value;
    REQUIRE(rs.target.statistic == TargetStatistic::sd);
    REQUIRE(rs.relative > 0.05);  // unmet at the start, so the projection is a real one
    REQUIRE(rm.relative > 0.03);
    const auto n_sd = static_cast<std::size_t>(window_needed(rs, 4000.0));
    const auto n_mean = static_cast<std::size_t>(window_needed(rm, 4000.0));
    const auto later_sd = cfddem::signal::standard_deviation_with_uncertainty(ar1(0.95, n_sd, rng, 10.0));
    const auto later_mean = cfddem::signal::mean_with_uncertainty(ar1(0.95, n_mean, rng, 10.0));
    reached_sd.push_back(later_sd.half_width() / later_sd.value / 0.05);
    reached_mean.push_back(later_mean.half_width() / later_mean.value / 0.03);
  }
  for (auto* reached : {&reached_sd, &reached_mean}) {
    std::sort(reached->begin(), reached->end());
    const double median = (*reached)[reached->size() / 2];
    const auto met = std::count_if(reached->begin(), reached->end(), [](double x) { return x <= 1.0; });
    INFO((reached == &reached_sd ? "sd" : "mean") << ": median reached / target " << median << ", met " << met);
    CHECK(median == Approx(1.0).margin(0.10));
    CHECK(met >= 60);
    CHECK(met <= 140);
  }
}

TEST_CASE("the window a frequency target needs: reached at the median over many seeds, t included", "[analysis][targets]") {
  // A 3 Hz line 0.8 Hz wide (a broad one, as the bed's) read over 7 s (five segments of four periods: t(4) = 2.78), projected to
  // a 10 % interval, then read again from new signals of the projected length. With the t factor
  // the median half-width reached is the target's; by the plain square-root rule, which ignores
  // that t falls as segments are added, the projected windows are too long and the median reached
  // falls well below the target. (The width rule alone: window_needed adds the floor of eight
  // segments, which the next test case checks.)
  const auto targets = parse_precision_targets(json{{"p.frequency", 0.10}}, "until");
  constexpr double kRate = 200;  // Hz: 67 samples a period
  std::vector<double> reached, reached_plain;
  for (unsigned seed = 0; seed < 200; ++seed) {
    const auto first = cfddem::test::bubbling(3.0, 0.8, kRate, static_cast<std::size_t>(7 * kRate), 100 + seed);
    const auto f = cfddem::signal::dominant_frequency_with_uncertainty(first, kRate);
    TargetReading r{targets[0]};
    r.available = true;
    r.relative = f.frequency.half_width() / f.frequency.value;
    r.effective_samples = f.frequency.effective_samples;
    if (r.relative <= 0.10) continue;  // met at once: nothing to project
    const double with_t = window_for_width(r, 7.0);
    r.effective_samples = 0;
    const double plain = window_for_width(r, 7.0);
    CHECK(plain > with_t);
    for (auto [seconds, out] : {std::pair{with_t, &reached}, {plain, &reached_plain}}) {
      const auto later = cfddem::test::bubbling(3.0, 0.8, kRate, static_cast<std::size_t>(seconds * kRate), 5000 + seed);
      const auto g = cfddem::signal::dominant_frequency_with_uncertainty(later, kRate);
      out->push_back(g.frequency.half_width() / g.frequency.value / 0.10);
    }
  }
  REQUIRE(reached.size() >= 120);
  std::sort(reached.begin(), reached.end());
  std::sort(reached_plain.begin(), reached_plain.end());
  const double median = reached[reached.size() / 2], median_plain = reached_plain[reached_plain.size() / 2];
  INFO("median reached / target: " << median << " (plain rule " << median_plain << ") over " << reached.size() << " seeds");
  CHECK(median == Approx(1.0).margin(0.10));
  CHECK(median_plain < 0.9);
}

TEST_CASE("a frequency precise enough from too few segments is not met, and needs eight", "[analysis][targets]") {
  // Five segments at 7 s reading 5 % against 10 %: unmet until the window holds eight, 7 x 8 / 5 =
  // 11.2 s; eight segments reading the same are met with the window they have.
  SeriesAnalysis a;
  ColumnStatistics p;
  p.name = "p";
  p.frequency = cfddem::signal::FrequencyEstimate{{3.0, 0.15 / 2.7764, 5.0}, 0.7, {2.9, 3.0, 3.1, 3.0, 3.0}};
  a.columns.push_back(p);
  const auto targets = parse_precision_targets(json{{"p.frequency", 0.10}}, "until");
  auto r = read_targets(a, targets)[0];
  CHECK(r.relative == Approx(0.05).epsilon(2e-3));
  CHECK_FALSE(r.met);
  CHECK(window_needed(r, 7.0) == Approx(11.2).epsilon(1e-14));
  a.columns[0].frequency->frequency.effective_samples = 8;
  r = read_targets(a, targets)[0];
  CHECK(r.met);
  CHECK(window_needed(r, 7.0) == 7.0);
}

TEST_CASE("a run stopped at its first precise frequency reading keeps the interval's coverage", "[analysis][targets][coverage]") {
  // The adaptive loop's rule on synthetic bubbling signals: read the frequency over 1 s to T for T =
  // 3, 4, ... 30 s and stop at the first reading read_targets calls met (10 %). Without the eight
  // segments' floor the stopped intervals covered the line's centre 222-253 times of 300 (74-84 %),
  // most runs stopping on four to seven segments; with it, 90-98 %.
  constexpr double kRate = 200;
  constexpr int kSeeds = 300;
  const auto targets = parse_precision_targets(json{{"p.frequency", 0.10}}, "until");
  for (const double linewidth : {0.15, 0.4, 0.8}) {
    for (const double f0 : {2.2, 3.1}) {
      int hits = 0, stopped = 0;
      for (int seed = 0; seed < kSeeds; ++seed) {
        const auto x = cfddem::test::bubbling(f0, linewidth, kRate, static_cast<std::size_t>(30 * kRate), 70000 + static_cast<unsigned>(seed));
        SeriesAnalysis a;
        a.columns.resize(1);
        a.columns[0].name = "p";
        for (int end = 3; end <= 30; ++end) {
          const std::vector<double> w(x.begin() + static_cast<long>(kRate), x.begin() + static_cast<long>(end * kRate));
          a.columns[0].frequency = cfddem::signal::dominant_frequency_with_uncertainty(w, kRate);
          if (all_met(read_targets(a, targets))) {
            ++stopped;
            break;
          }
        }
        const auto& f = a.columns[0].frequency->frequency;
        hits += std::abs(f.value - f0) <= f.half_width();
      }
      INFO("line " << linewidth << " Hz at " << f0 << " Hz: covered " << hits << " of " << kSeeds << ", " << stopped << " stopped before 30 s");
      CHECK(hits >= 0.90 * kSeeds);
      CHECK(hits <= 0.98 * kSeeds);
    }
  }
}
