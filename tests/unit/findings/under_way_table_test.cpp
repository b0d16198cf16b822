// Runs under way (a results folder's <profile>/in_progress/<id>/): read as pending runs with kept
// seconds, their p(45 mm) figures over the statistics window up to the kept end and no further.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "reports/findings/under_way_table.hpp"
#include "reports/results/under_way_readings.hpp"
#include "tests/scratch_folder.hpp"

using namespace cfddem;
using nlohmann::json;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

constexpr double kMean = 300, kAmplitude = 50, kNoise = 10, kFrequency = 3;  // Pa, Pa, Pa, Hz

// p(45 mm) = 300 + 50 sin(2 pi 3 t) + N(0, 10) every ms to `until`, then 10 kPa to until + 0.5 s: rows
// past the kept end that a window not cut there would count.
void write_series(const fs::path& file, double until) {
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, kNoise);
  std::ofstream out(file);
  out << "time,pressure_z45mm\n";
  for (int k = 0; k * 1e-3 <= until + 0.5; ++k) {
    const double t = k * 1e-3;
    const double p = t <= until + 1e-9 ? kMean + kAmplitude * std::sin(2 * M_PI * kFrequency * t) + noise(random) : 1e4;
    out << fmt::format("{:.6f},{:.9g}\n", t, p);
  }
}

// Three pending runs: `a` under way to 12 s, `b` under way with a scene lacking its window, `c` with
// no in_progress.json (not under way: keep_results.py writes it last).
fs::path make_results() {
  static const fs::path root = test::scratch_folder("under-way-test");
  const fs::path dir = root / "c3";
  fs::remove_all(dir);
  const fs::path profile = dir / "adaptive";
  for (const char* id : {"a", "b", "c"}) fs::create_directories(profile / "in_progress" / id);
  std::ofstream(dir / "campaign.json") << json{{"name", "dr"}, {"study", "domain_resolution"}}.dump();
  const auto grid = [](int nx, double ratio) {
    return json{{"dr", {{"cells", {nx, 3, 183}}, {"cell_to_particle", ratio}, {"domain_to_cell", 26.26}}}};
  };
  std::ofstream(profile / "plan.json") << json{{"runs", {{{"id", "a"}, {"parameters", grid(33, 1.753)}},
                                                         {{"id", "b"}, {"parameters", grid(25, 2.4)}},
                                                         {{"id", "c"}, {"parameters", grid(18, 3.79)}}}}}.dump();
  for (const char* id : {"a", "b", "c"}) write_series(profile / "in_progress" / id / "series.csv", 12.0);
  std::ofstream(profile / "in_progress" / "a" / "resolved_scene.json") << json{{"statistics", {{"window", {1.0, 13.0}}}}}.dump();
  std::ofstream(profile / "in_progress" / "b" / "resolved_scene.json") << json{{"time", {{"duration", 13.0}}}}.dump();
  for (const char* id : {"a", "b"}) std::ofstream(profile / "in_progress" / id / "in_progress.json") << json{{"series_until", 12.0}}.dump();
  return dir;
}

}  // namespace

TEST_CASE("a run under way reads as pending, its figures over its window to the kept end", "[findings][under_way]") {
  const auto campaign = results::read_campaign_results(make_results());
  REQUIRE(campaign.profiles.size() == 1);
  const auto& profile = campaign.profiles[0];
  CHECK(profile.count("pending") == 3);  // no verdict reads them
  REQUIRE(profile.under_way.size() == 2);
  CHECK(profile.under_way[0].id == "a");
  CHECK(profile.under_way[0].series_until == 12.0);

  const auto r = results::readings_of(profile.under_way[0]);
  CHECK(r.window == std::array<double, 2>{1.0, 12.0});  // the scene's start, the kept end
  // Over 1-12 s: mean 300, SD sqrt(50^2 / 2 + 10^2) = 36.74 Pa, a 3 Hz line; the 10 kPa rows past
  // 12 s would move the mean by some 400 Pa.
  const double sd = std::sqrt(kAmplitude * kAmplitude / 2 + kNoise * kNoise);
  CHECK(r.pressure_45mm_mean == Approx(kMean).margin(1.0));
  CHECK(r.pressure_45mm_sd == Approx(sd).margin(1.0));
  CHECK(r.pressure_frequency == Approx(kFrequency).margin(0.1));
  for (const double hw : {r.pressure_45mm_mean_half_width, r.pressure_45mm_sd_half_width, r.pressure_frequency_half_width}) {
    CHECK(std::isfinite(hw));
    CHECK(hw > 0);
  }
  CHECK(r.pressure_45mm_sd_half_width < 0.1 * sd);
  CHECK(r.pressure_frequency_half_width < 0.1 * kFrequency);
}

TEST_CASE("the report tables the runs under way, a run it cannot read in its row", "[findings][under_way]") {
  const auto campaign = results::read_campaign_results(make_results());
  const auto& profile = campaign.profiles[0];
  const findings::CampaignContext c{campaign, profile, {}, {}, nullptr};
  const auto table = findings::under_way_table(c);
  REQUIRE(table);
  REQUIRE(table->rows.size() == 2);
  const auto& a = table->rows[0];
  CHECK(a[0] == "`a`");
  CHECK(a[1] == "33 x 3 x 183");
  CHECK(a[2] == "1.75");
  CHECK(a[4] == "1-12 s");
  CHECK_THAT(a[6], Contains(" +- "));
  CHECK(a[7].rfind("3", 0) == 0);
  const auto& b = table->rows[1];
  CHECK_THAT(b[4], Contains("could not be read") && Contains("statistics.window"));
  CHECK(b.size() == table->header.size());
  CHECK_THAT(table->caption, Contains("no verdict"));

  results::ProfileResults finished;
  const findings::CampaignContext none{campaign, finished, {}, {}, nullptr};
  CHECK_FALSE(findings::under_way_table(none));
}
