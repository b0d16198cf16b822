// An adaptive run's loop against a stand-in solver: each extension appends the samples of white
// noise up to the new end and rewrites the summary, so the loop's stopping point follows from the
// interval of a mean of n independent samples, 1.98 sigma / sqrt(n).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <random>

#include <fmt/format.h>

#include "studies/campaign/adaptive_run.hpp"
#include "studies/campaign/run_progress.hpp"
#include "tests/scratch_folder.hpp"

namespace fs = std::filesystem;
using namespace cfddem::campaign;
using nlohmann::json;

namespace {

constexpr double kInterval = 0.01;  // s between samples
constexpr double kMean = 100.0, kSigma = 10.0;

// A run folder whose series.csv holds noise from t = 0 to `end`, window from 0.1 s.
class FakeRun {
 public:
  explicit FakeRun(const std::string& name) : dir_(cfddem::test::scratch_folder("adaptive-run") / name) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "series.csv") << "time,p\n";
  }
  const fs::path& dir() const { return dir_; }
  int extend(double end) {
    ++extensions_;
    std::ofstream out(dir_ / "series.csv", std::ios::app);
    for (; (samples_ + 1) * kInterval <= end + 1e-9; ++samples_)
      out << fmt::format("{:.6f},{:.9g}\n", (samples_ + 1) * kInterval, kMean + kSigma * noise_(random_));
    out.close();
    max_ = std::max(max_, 0.01 * end);  // a column whose maximum grows with the run: 1 % of the end time
    std::ofstream(dir_ / "summary.json") << json{{"simulated_seconds", end},
                                                 {"statistics_window", {0.1, end}},
                                                 {"statistics", {{"growing", {{"max", max_}}}}}}
                                                .dump();
    std::ofstream(dir_ / "resolved_scene.json")
        << json{{"time", {{"duration", end}}}, {"statistics", {{"window", {0.1, end}}}}}.dump();
    return 0;
  }
  int extensions() const { return extensions_; }

 private:
  fs::path dir_;
  std::mt19937 random_{2026};
  std::normal_distribution<double> noise_{0.0, 1.0};
  int samples_ = 0;
  int extensions_ = 0;
  double max_ = 0;
};

AdaptiveSettings settings(const json& until, double max_duration, double step) {
  return {until, cfddem::analysis::parse_precision_targets(until, "until"), max_duration, step, {}, {}};
}

}  // namespace

TEST_CASE("an adaptive run extends until its mean is known to the target, then stops", "[campaign][adaptive]") {
  FakeRun run("met");
  run.extend(0.5);  // the profile's own duration: 40 samples in the window
  // 2 % of 100 needs 1.98 x 10 / sqrt(n) <= 2, n >= 98: the window reaches it at 1.1 s or soon after.
  const auto s = settings({{"p.mean", 0.02}}, 5.0, 0.25);
  const auto r = continue_until_precise(run.dir(), s, 0.5, [&](double t) { return run.extend(t); });
  CHECK(r.ok);
  CHECK(r.stopped == "every precision target met");
  REQUIRE(r.readings.size() == 1);
  CHECK(r.readings[0].met);
  CHECK(r.readings[0].relative <= 0.02);
  REQUIRE(r.durations.size() >= 2);
  CHECK(r.durations.front() == Approx(0.5));
  CHECK(r.durations.back() >= 1.0);  // not before n ~ 98 (0.98 s of window, minus the autocorrelation luck)
  CHECK(r.durations.back() <= 2.0);
  for (std::size_t i = 1; i < r.durations.size(); ++i) CHECK(r.durations[i] == Approx(r.durations[i - 1] + 0.25));
  const json j = to_json(r, s);
  CHECK(j["stopped"] == "every precision target met");
  CHECK(j["targets"][0]["met"] == true);
}

TEST_CASE("an adaptive run stops at its maximum duration with its targets unmet, and says so", "[campaign][adaptive]") {
  FakeRun run("max");
  run.extend(0.5);
  const auto r = continue_until_precise(run.dir(), settings({{"p.mean", 1e-4}}, 1.2, 0.5), 0.5,
                                        [&](double t) { return run.extend(t); });
  CHECK(r.ok);
  CHECK(r.stopped.find("maximum duration 1.2 s reached") != std::string::npos);
  CHECK(r.durations == std::vector<double>{0.5, 1.0, 1.2});  // the last step cut at the maximum
  CHECK_FALSE(r.readings[0].met);
}

TEST_CASE("a failed extension ends the adaptive run as failed", "[campaign][adaptive]") {
  FakeRun run("failed");
  run.extend(0.5);
  const auto r = continue_until_precise(run.dir(), settings({{"p.mean", 1e-4}}, 2.0, 0.5), 0.5, [](double) { return 1; });
  CHECK_FALSE(r.ok);
  CHECK(r.stopped.find("from 0.5 s to 1 s failed") != std::string::npos);
}

TEST_CASE("an adaptive run killed during an extension first finishes that extension", "[campaign][adaptive]") {
  FakeRun run("killed");
  run.extend(0.5);
  fs::remove(run.dir() / "summary.json");  // what `cfddem extend` leaves while it runs
  std::ofstream(run.dir() / "resolved_scene.json")
      << json{{"time", {{"duration", 0.75}}}, {"statistics", {{"window", {0.1, 0.75}}}}}.dump();
  std::vector<double> asked;
  const auto r = continue_until_precise(run.dir(), settings({{"p.mean", 0.5}}, 2.0, 0.25), 0.5, [&](double t) {
    asked.push_back(t);
    return run.extend(t);
  });
  CHECK(r.ok);
  REQUIRE_FALSE(asked.empty());
  CHECK(asked.front() == 0.75);
  REQUIRE(r.durations.size() >= 2);  // the first segment's end, then the killed extension's
  CHECK(r.durations[0] == 0.5);
  CHECK(r.durations[1] == 0.75);
}

TEST_CASE("an adaptive run that goes on from a later end lists the ends its killed attempts passed", "[campaign][adaptive]") {
  FakeRun run("resumed");
  run.extend(0.5);
  run.extend(1.0);
  run.extend(1.1);  // a killed attempt's extensions, the last cut at the maximum
  const auto r = continue_until_precise(run.dir(), settings({{"p.mean", 1e-4}}, 1.1, 0.5), 0.5,
                                        [&](double t) { return run.extend(t); });
  CHECK(r.durations == std::vector<double>{0.5, 1.0, 1.1});
  CHECK(run.extensions() == 3);  // none by this attempt: the maximum was already reached
}

TEST_CASE("an adaptive run whose window maximum already exceeds a limit stops early: decided", "[campaign][adaptive]") {
  FakeRun run("decided");
  run.extend(0.5);
  auto s = settings({{"p.mean", 1e-4}}, 5.0, 0.5);
  s.stop_when_above = {{"growing", 0.012}, {"absent", 0.0}};  // 0.005, 0.01, 0.015 at 0.5, 1.0, 1.5 s
  const auto r = continue_until_precise(run.dir(), s, 0.5, [&](double t) { return run.extend(t); });
  CHECK(r.ok);
  CHECK(r.durations == std::vector<double>{0.5, 1.0, 1.5});
  CHECK(r.stopped.find("decided early: the window's maximum of growing, 0.015, exceeds 0.012") != std::string::npos);
  CHECK(to_json(r, s).at("stop_when_above").at("growing") == 0.012);
}

TEST_CASE("an adaptive run in progress keeps its readings and the end they project, for status", "[campaign][adaptive]") {
  FakeRun run("progress");
  run.extend(0.5);
  const auto s = settings({{"p.mean", 0.02}}, 5.0, 0.25);
  std::vector<double> projections;
  const auto r = continue_until_precise(run.dir(), s, 0.5, [&](double t) {
    // Between two readings: the last one is on disk, read over the window so far.
    const json p = json::parse(std::ifstream(run.dir() / kAdaptiveProgressFile));
    const double end = p.at("window")[1].get<double>();
    CHECK(end == Approx(t - 0.25));
    CHECK(p.at("window")[0] == 0.1);
    const auto& target = p.at("targets")[0];
    CHECK_FALSE(target.at("met").get<bool>());
    // The square-root rule with Student's t (analysis::window_needed, tested there), from what the
    // file says of the reading; a little short of the plain rule's (window) (relative / accepted)^2.
    cfddem::analysis::TargetReading reading{s.targets[0]};
    reading.available = true;
    reading.relative = target.at("relative_half_width").get<double>();
    reading.effective_samples = target.at("effective_samples").get<double>();
    CHECK(reading.effective_samples > 1);
    const double needs = target.at("needs_duration").get<double>();
    CHECK(needs == Approx(0.1 + cfddem::analysis::window_needed(reading, end - 0.1)).epsilon(1e-12));
    const double ratio = reading.relative / 0.02;
    CHECK(needs < 0.1 + (end - 0.1) * ratio * ratio);
    CHECK(p.at("projected_duration").get<double>() == Approx(std::min(5.0, target.at("needs_duration").get<double>())));
    projections.push_back(p.at("projected_duration").get<double>());
    // What status shows of it, with a solver's progress line in the log (joined by carriage returns).
    std::ofstream(run.dir() / "log.txt") << "start\nt = 0.1 / 1 s, 90.5 wall s per simulated s, 3 SIMPLE it., ETA 81 s\r"
                                         << fmt::format("t = {} / {} s, 120 wall s per simulated s, 3 SIMPLE it., ETA 9 s\r", end, t);
    const auto shown = run_progress(run.dir());
    REQUIRE(shown);
    CHECK(shown->at("simulated") == Approx(end));
    CHECK(shown->at("segment_end") == Approx(t));
    CHECK(shown->at("wall_per_simulated") == 120.0);
    CHECK(shown->at("remaining_wall_hours").get<double>() ==
          Approx(std::max(0.0, projections.back() - end) * 120.0 / 3600.0));
    return run.extend(t);
  });
  REQUIRE(r.stopped == "every precision target met");
  CHECK_FALSE(fs::exists(run.dir() / kAdaptiveProgressFile));  // gone as the run stops
  // One reading on disk before each extension (the rule's accuracy over many seeds:
  // precision_targets_test.cpp).
  CHECK(projections.size() == static_cast<std::size_t>(run.extensions() - 1));
}

TEST_CASE("an adaptive run whose target's interval lies below a limit stops early: decided", "[campaign][adaptive]") {
  // The noise's SD is 10 (sigma): at 0.5 s (40 samples) its 95 % interval is about 10 +- 2.5, below
  // 15 but not below 5. A target of 0.1 % could not be met within the 1 s maximum.
  FakeRun run("below");
  run.extend(0.5);
  auto s = settings({{"p.sd", 1e-3}}, 1.0, 0.5);
  s.stop_when_below = {{"p.sd", 15.0}};
  const auto r = continue_until_precise(run.dir(), s, 0.5, [&](double t) { return run.extend(t); });
  CHECK(r.ok);
  CHECK(r.durations == std::vector<double>{0.5});
  CHECK(r.stopped.find("decided early: the 95 % interval of p.sd, ") != std::string::npos);
  CHECK(r.stopped.find("lies below 15") != std::string::npos);
  REQUIRE(r.readings.size() == 1);
  CHECK(r.readings[0].value + r.readings[0].half_width < 15.0);
  CHECK(r.readings[0].value - r.readings[0].half_width > 5.0);
  CHECK(to_json(r, s).at("stop_when_below").at("p.sd") == 15.0);
  CHECK(settings_from_json(settings_json(s), "settings").stop_when_below == s.stop_when_below);

  FakeRun above("not-below");
  above.extend(0.5);
  s.stop_when_below = {{"p.sd", 5.0}};
  const auto to_maximum = continue_until_precise(above.dir(), s, 0.5, [&](double t) { return above.extend(t); });
  CHECK(to_maximum.durations == std::vector<double>{0.5, 1.0});
  CHECK(to_maximum.stopped.find("maximum duration 1 s reached") != std::string::npos);
}
