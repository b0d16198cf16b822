// The second published bed's comparison: interpolation, the spout's width at half its peak and the
// differences at the measured points, against profiles with exact answers; and the shipped data.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "reports/findings/profile_findings.hpp"
#include "reports/results/published_profiles.hpp"
#include "tests/scratch_folder.hpp"

using namespace cfddem;
using results::SpeedProfile;

namespace {
// A triangle of height `peak` on [-half_base, half_base], zero outside, sampled every `step` on [-0.1, 0.1].
SpeedProfile triangle(double peak, double half_base, double step, double shift = 0) {
  SpeedProfile p;
  for (double x = -0.1; x <= 0.1 + 1e-12; x += step) {
    p.x.push_back(x);
    p.speed.push_back(peak * std::max(0.0, 1 - std::abs(x - shift) / half_base));
  }
  return p;
}
}  // namespace

TEST_CASE("a profile interpolates linearly between its points and is unknown outside", "[findings][profiles]") {
  const SpeedProfile p{"h", 0.1, {0.0, 0.01, 0.03}, {1.0, 3.0, 2.0}, {}};
  CHECK(findings::profile_at(p, 0.005) == Approx(2.0));
  CHECK(findings::profile_at(p, 0.02) == Approx(2.5));
  CHECK(findings::profile_at(p, 0.03) == 2.0);
  CHECK(findings::profile_at(p, 0.0) == 1.0);
  CHECK(std::isnan(findings::profile_at(p, -0.001)));
  CHECK(std::isnan(findings::profile_at(p, 0.031)));
}

TEST_CASE("the width at half the peak of a triangle is half its base", "[findings][profiles]") {
  // Half the height of a triangle of base 2 b is reached at +-b/2: the width is b, on any sampling
  // whose points fall on the linear flanks.
  CHECK(findings::half_peak_width(triangle(0.8, 0.04, 0.005)) == Approx(0.04).epsilon(1e-9));
  CHECK(findings::half_peak_width(triangle(0.8, 0.04, 0.002, 0.01)) == Approx(0.04).epsilon(1e-9));
  // A second, lower hump beyond the first crossing does not widen it.
  SpeedProfile two = triangle(0.8, 0.04, 0.005);
  for (std::size_t n = 0; n < two.x.size(); ++n)
    if (two.x[n] > 0.06) two.speed[n] = 0.39;
  CHECK(findings::half_peak_width(two) == Approx(0.04).epsilon(1e-9));
  // A profile that never falls to half its peak on one side has no width.
  SpeedProfile ramp{"r", 0, {0, 0.01, 0.02, 0.03}, {0.1, 0.5, 0.9, 1.0}, {}};
  CHECK(std::isnan(findings::half_peak_width(ramp)));
}

TEST_CASE("the differences are taken at the measured points inside the model's range", "[findings][profiles]") {
  const SpeedProfile measured = triangle(0.8, 0.04, 0.005);
  // The model 0.1 m/s faster everywhere: mean and RMS difference 0.1, peaks 0.9 against 0.8.
  SpeedProfile faster = triangle(0.8, 0.04, 0.001);
  for (double& s : faster.speed) s += 0.1;
  const auto c = findings::compare_profiles(faster, measured);
  CHECK(c.points == static_cast<int>(measured.x.size()));
  CHECK(c.mean_difference == Approx(0.1).epsilon(1e-9));
  CHECK(c.rms_difference == Approx(0.1).epsilon(1e-9));
  CHECK(c.measured_peak == Approx(0.8));
  CHECK(c.model_peak == Approx(0.9));
  CHECK(c.measured_width == Approx(0.04).epsilon(1e-9));
  CHECK(std::isnan(c.model_peak_half_width));  // no intervals: none counted
  CHECK(c.points_outside_interval == -1);
  // With intervals of half-width 0.15 up to x = 0.01 and 0.05 beyond (the model's points 1 mm apart),
  // the 0.1 m/s difference lies outside exactly at the measured points beyond x = 0.01.
  for (const double x : faster.x) faster.half_width.push_back(x <= 0.01 + 1e-12 ? 0.15 : 0.05);
  const auto ci = findings::compare_profiles(faster, measured);
  int expected = 0;
  for (const double x : measured.x)
    if (x > 0.0105) ++expected;
  CHECK(ci.points_outside_interval == expected);
  CHECK(ci.model_peak_half_width == 0.15);  // the peak at x = 0
  // A model covering only x >= 0 is compared there alone: differences +-d alternate to RMS d, mean 0.
  SpeedProfile half;
  std::vector<double> xs;
  for (std::size_t n = 0; n < measured.x.size(); ++n)
    if (measured.x[n] >= -1e-12) xs.push_back(measured.x[n]);
  for (std::size_t n = 0; n < xs.size(); ++n) {
    half.x.push_back(xs[n]);
    half.speed.push_back(findings::profile_at(measured, xs[n]) + (n % 2 ? -0.05 : 0.05));
  }
  const auto h = findings::compare_profiles(half, measured);
  CHECK(h.points == static_cast<int>(xs.size()));
  CHECK(h.rms_difference == Approx(0.05).epsilon(1e-9));
  CHECK(std::abs(h.mean_difference) <= 0.05 / static_cast<double>(xs.size()) + 1e-12);
}

TEST_CASE("the shipped Yue et al. profiles: six heights, a spout on the axis", "[findings][profiles]") {
  const auto profiles = results::read_yue2020_profiles(results::validation_data_folder());
  REQUIRE(profiles.size() == 6);
  CHECK(profiles.front().name == "h015");
  CHECK(profiles.back().height_ratio == 0.80);
  for (const auto& p : profiles) {
    INFO(p.name);
    CHECK(p.x.size() == 40);
    CHECK(p.x.front() == Approx(-0.136).margin(0.001));
    CHECK(p.x.back() == Approx(0.136).margin(0.001));
    // The spout: the peak within 11 mm of the axis, 0.43-0.87 m/s, rising with height (the data's).
    const auto peak = std::max_element(p.speed.begin(), p.speed.end()) - p.speed.begin();
    CHECK(std::abs(p.x[static_cast<std::size_t>(peak)]) < 0.011);
    CHECK(p.speed[static_cast<std::size_t>(peak)] > 0.43);
    CHECK(p.speed[static_cast<std::size_t>(peak)] < 0.87);
  }
  CHECK(profiles[0].speed[19] == 0.4367);  // verbatim from the file: x = -3.521 mm at H/H0 0.15
}

TEST_CASE("a run's probe line reads as the speed of the mean particle velocity, empty points left out",
          "[findings][profiles]") {
  const auto dir = test::scratch_folder("profile-line");
  std::ofstream f(dir / "line_h015.csv");
  f << "s,x,y,z,void_fraction_mean,void_fraction_sd,pressure_mean,pressure_sd,gas_u_mean,gas_v_mean,gas_w_mean,gas_u_sd,"
       "gas_v_sd,gas_w_sd,solids_volume_fraction,particle_u_mean,particle_v_mean,particle_w_mean,particle_u_rms,"
       "particle_v_rms,particle_w_rms,solids_flux_x,solids_flux_y,solids_flux_z\n";
  f << "0,0.10,0.02,0.03,1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n";          // no particle ever: left out
  f << "0.04,0.14,0.02,0.03,0.5,0,0,0,0,0,0,0,0,0,0.5,0.3,0,0.4,0,0,0,0,0,0\n";  // |(0.3, 0, 0.4)| = 0.5
  f << "0.08,0.18,0.02,0.03,0.5,0,0,0,0,0,0,0,0,0,0.6,0,0.12,-0.05,0,0,0,0,0,0\n";
  f.close();
  const auto p = results::read_line_speed(dir, "h015", 0.14);
  REQUIRE(p.x.size() == 2);
  CHECK(p.x[0] == Approx(0.0).margin(1e-15));
  CHECK(p.speed[0] == Approx(0.5).epsilon(1e-15));
  CHECK(p.x[1] == Approx(0.04));
  CHECK(p.speed[1] == Approx(0.13).epsilon(1e-15));
  CHECK(p.half_width.empty());  // a line written before the intervals
  CHECK_THROWS(results::read_line_speed(dir, "h030", 0.14));
  // A line with the interval columns: the speed's half-width per point, nan where undefined.
  std::ofstream g(dir / "line_h030.csv");
  g << "s,x,y,z,solids_volume_fraction,particle_u_mean,particle_v_mean,particle_w_mean,particle_speed,particle_speed_ci\n";
  g << "0,0.10,0.02,0.06,0.5,0.3,0,0.4,0.5,0.02\n";
  g << "0.04,0.14,0.02,0.06,0.5,0,0,0,0,nan\n";
  g.close();
  const auto q = results::read_line_speed(dir, "h030", 0.14);
  REQUIRE(q.half_width.size() == 2);
  CHECK(q.half_width[0] == 0.02);
  CHECK(std::isnan(q.half_width[1]));
}
