// find_reusable on donor folders written by hand: a donor that stopped on a frequency read from fewer
// segments than a stop needs now (precision_targets.hpp) is no finished run of today's profile, but
// the start of one where it kept its state.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "studies/analysis/precision_targets.hpp"
#include "studies/campaign/run_reuse.hpp"

namespace fs = std::filesystem;
using namespace cfddem::campaign;
using nlohmann::json;

namespace {

const json kUntil{{"p.frequency", 0.10}};

AdaptiveSettings thirty_seconds() {
  AdaptiveSettings s;
  s.until = kUntil;
  s.targets = cfddem::analysis::parse_precision_targets(kUntil, "until");
  s.max_duration = 30;
  s.step = 1;
  return s;
}

// <folder>/adaptive/runs/donor: stopped with its targets met at 8 s, the frequency read from
// `segments` segments (none: a record from before segments were written), its state kept or not.
fs::path write_donor(const std::string& name, const json& scene, std::optional<double> segments, bool state) {
  const fs::path folder = fs::temp_directory_path() / ("cfddem-run-reuse-" + name);
  fs::remove_all(folder);
  const fs::path dir = folder / "adaptive" / "runs" / "donor";
  fs::create_directories(dir);
  json target{{"target", "p.frequency"}, {"met", true}, {"value", 2.35}, {"relative_half_width", 0.099}};
  if (segments) target["effective_samples"] = *segments;
  std::ofstream(dir / "run.json") << json{{"ok", true}, {"wall_seconds", 100.0}}.dump();
  std::ofstream(dir / "summary.json") << json{{"end_time", 8.0}}.dump();
  std::ofstream(dir / "scene.json") << scene.dump();
  std::ofstream(dir / "adaptive.json") << json{{"until", kUntil}, {"stop_when_above", json::object()}, {"step", 1.0},
                                               {"max_duration", 10.0}, {"durations", {3, 4, 5, 6, 7, 8}},
                                               {"stopped", std::string(kStoppedTargetsMet) + " at 8 s"},
                                               {"targets", {target}}}
                                              .dump();
  if (state) std::ofstream(dir / "state.bin") << "state";
  return folder;
}

}  // namespace

TEST_CASE("a donor met on too few frequency segments is continued, not copied", "[campaign][reuse]") {
  const json scene{{"name", "bed"}, {"duration", 3.0}};
  const PlannedRun run{"ratio-1-abc", json::object(), scene};
  const auto settings = thirty_seconds();
  SECTION("eight segments: the stop today's rule makes too, copied") {
    const auto found = find_reusable(run, &settings, {write_donor("eight", scene, 8.0, true)});
    REQUIRE(found);
    CHECK_FALSE(found->continues);
  }
  SECTION("four segments, state kept: continued from 8 s") {
    const auto found = find_reusable(run, &settings, {write_donor("four", scene, 4.0, true)});
    REQUIRE(found);
    CHECK(found->continues);
    CHECK(found->why.find("fewer than the 8 segments") != std::string::npos);
  }
  SECTION("no segment count recorded, state kept: continued") {
    const auto found = find_reusable(run, &settings, {write_donor("unknown", scene, std::nullopt, true)});
    REQUIRE(found);
    CHECK(found->continues);
  }
  SECTION("four segments and no state: nothing to reuse") {
    CHECK_FALSE(find_reusable(run, &settings, {write_donor("stateless", scene, 4.0, false)}));
  }
  SECTION("another scene: nothing to reuse") {
    CHECK_FALSE(find_reusable(run, &settings, {write_donor("other", json{{"name", "other"}}, 8.0, true)}));
  }
}
