#include "reports/findings/profile_findings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "reports/findings/figure_data.hpp"
#include "solver/core/input_error.hpp"
#include "studies/plot/gnuplot.hpp"

namespace cfddem::findings {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Where the profile crosses `level` between points n and n + 1 (linear).
double crossing(const results::SpeedProfile& p, std::size_t n, double level) {
  const double s0 = p.speed[n], s1 = p.speed[n + 1];
  return p.x[n] + (level - s0) / (s1 - s0) * (p.x[n + 1] - p.x[n]);
}

struct RunProfiles {
  results::SpeedProfile measured, middle, front;  // middle/front empty when the run has no such line
};

results::SpeedProfile line_or_empty(const results::RunResult& run, const std::string& name, double mid_plane) {
  try {
    return results::read_line_speed(run.folder, name, mid_plane);
  } catch (const core::InputError&) {
    return {};
  }
}

std::vector<RunProfiles> profiles_of(const results::RunResult& run, const std::vector<results::SpeedProfile>& measured) {
  const double mid_plane = run.scene.at("domain").at("size").at(0).get<double>() / 2;
  std::vector<RunProfiles> out;
  for (const auto& m : measured)
    out.push_back({m, line_or_empty(run, m.name, mid_plane), line_or_empty(run, m.name + "_front", mid_plane)});
  return out;
}

// "H/H0 0.15 (30 mm)": the measured height, in the table and over each panel.
std::string height_label(const results::SpeedProfile& measured) {
  return fmt::format("H/H0 {:.2f} ({:.0f} mm)", measured.height_ratio, measured.height_ratio * results::kYue2020StaticHeight * 1e3);
}

std::string millimetres(double metres) { return std::isfinite(metres) ? number(metres * 1e3) : "n/a"; }

// "0.657 +- 0.012", or the peak alone when the run has no intervals.
std::string peak(const ProfileComparison& c) {
  return std::isfinite(c.model_peak_half_width) ? number(c.model_peak) + " +- " + number(c.model_peak_half_width, 2)
                                                : number(c.model_peak);
}

std::string outside(const ProfileComparison& c) {
  return c.points_outside_interval < 0 ? "n/a" : fmt::format("{} of {}", c.points_outside_interval, c.points);
}

document::Table comparison_table(const std::vector<RunProfiles>& profiles) {
  document::Table t{{"height", "points", "peak measured [m/s]", "peak mid-depth / front", "width measured [mm]",
                     "width mid-depth / front", "RMS difference mid-depth / front [m/s]", "mean difference mid-depth / front",
                     "outside the model's 95 % interval, mid-depth / front"},
                    {},
                    "Peak: the largest time-averaged particle speed across the width, +- the half-width of its 95 % "
                    "interval (batch means of the run's samples, where the run kept them); width: of the spout at half "
                    "its peak; differences model - measured at the measured points (linear interpolation of the "
                    "model's probe line, 70 points across the width); outside: the measured points farther from the "
                    "model than its own interval there (the PIV's own uncertainty is not published). Mid-depth: "
                    "y = 20 mm; front: the cells at the front wall, where PIV looks."};
  for (const auto& p : profiles) {
    if (p.middle.x.empty()) continue;
    const bool has_front = !p.front.x.empty();
    const auto mid = compare_profiles(p.middle, p.measured);
    const auto front = has_front ? compare_profiles(p.front, p.measured) : ProfileComparison{};
    const auto pair = [&](const std::string& a, const std::string& b) { return a + " / " + (has_front ? b : "n/a"); };
    t.rows.push_back({height_label(p.measured),
                      std::to_string(mid.points), number(mid.measured_peak), pair(peak(mid), peak(front)),
                      millimetres(mid.measured_width), pair(millimetres(mid.model_width), millimetres(front.model_width)),
                      pair(number(mid.rms_difference, 2), number(front.rms_difference, 2)),
                      pair(number(mid.mean_difference, 2), number(front.mean_difference, 2)),
                      pair(outside(mid), outside(front))});
  }
  return t;
}

// x [mm], speed, and the half-width of its interval where the profile has one.
std::vector<std::vector<double>> rows_of(const results::SpeedProfile& p) {
  std::vector<std::vector<double>> rows;
  for (std::size_t n = 0; n < p.x.size(); ++n) {
    rows.push_back({p.x[n] * 1e3, p.speed[n]});
    if (!p.half_width.empty()) rows.back().push_back(std::isfinite(p.half_width[n]) ? p.half_width[n] : 0.0);
  }
  return rows;
}

// The model's 95 % interval as a shaded band under its line.
std::string band(const std::string& block, const results::SpeedProfile& p, const char* colour) {
  if (p.half_width.empty()) return "";
  return fmt::format("${} using 1:($2-$3):($2+$3) with filledcurves fc rgb '{}' fs transparent solid 0.25 noborder notitle, ",
                     block, colour);
}

std::string profiles_figure(const CampaignContext& c, const results::RunResult& run, const std::vector<RunProfiles>& profiles) {
  std::string data, panels;
  for (std::size_t k = 0; k < profiles.size(); ++k) {
    const auto& p = profiles[k];
    data += datablock(fmt::format("m{}", k), rows_of(p.measured));
    std::string bands, lines;
    if (!p.middle.x.empty()) {
      data += datablock(fmt::format("c{}", k), rows_of(p.middle));
      bands += band(fmt::format("c{}", k), p.middle, "#1f4e79");
      lines += fmt::format(", $c{} using 1:2 with lines lw 2 lc rgb '#1f4e79' title 'cfddem, mid-depth'", k);
    }
    if (!p.front.x.empty()) {
      data += datablock(fmt::format("f{}", k), rows_of(p.front));
      bands += band(fmt::format("f{}", k), p.front, "#c0504d");
      lines += fmt::format(", $f{} using 1:2 with lines lw 2 dt 2 lc rgb '#c0504d' title 'cfddem, front wall'", k);
    }
    const std::string plot =
        fmt::format("plot {}$m{} using 1:2 with points pt 7 ps 0.8 lc rgb 'black' title 'Yue et al. (2020)'", bands, k) + lines;
    panels += fmt::format("set title {} font ',10'\n{}\n",
                          plot::gnuplot_string(height_label(p.measured)),
                          plot);
  }
  const auto png = c.figure_name("speed_profiles_" + run.id);
  plot::render_png(data +
                       "set xlabel 'x from the mid-plane [mm]' font ',9'\nset ylabel 'particle speed [m/s]' font ',9'\n"
                       "set xrange [-140:140]\nset yrange [0:*]\nset grid\nset tics font ',8'\nset key top left font ',8'\n"
                       "set multiplot layout 3,2 rowsfirst\n" +
                       panels + "unset multiplot\n",
                   png, {1100, 1200});
  return png;
}

}  // namespace

double profile_at(const results::SpeedProfile& p, const std::vector<double>& values, double x) {
  if (p.x.empty() || x < p.x.front() || x > p.x.back()) return kNaN;
  const auto upper = std::upper_bound(p.x.begin(), p.x.end(), x);
  if (upper == p.x.end()) return values.back();
  const auto n = static_cast<std::size_t>(upper - p.x.begin()) - 1;
  const double t = (x - p.x[n]) / (p.x[n + 1] - p.x[n]);
  return values[n] + t * (values[n + 1] - values[n]);
}

double profile_at(const results::SpeedProfile& p, double x) { return profile_at(p, p.speed, x); }

double half_peak_width(const results::SpeedProfile& p) {
  if (p.x.size() < 3) return kNaN;
  const auto peak = static_cast<std::size_t>(std::max_element(p.speed.begin(), p.speed.end()) - p.speed.begin());
  const double half = p.speed[peak] / 2;
  double left = kNaN, right = kNaN;
  for (std::size_t n = peak; n > 0; --n)
    if (p.speed[n - 1] < half) {
      left = crossing(p, n - 1, half);
      break;
    }
  for (std::size_t n = peak; n + 1 < p.x.size(); ++n)
    if (p.speed[n + 1] < half) {
      right = crossing(p, n, half);
      break;
    }
  return right - left;
}

ProfileComparison compare_profiles(const results::SpeedProfile& model, const results::SpeedProfile& measured) {
  ProfileComparison c;
  const bool intervals = !model.half_width.empty();
  c.points_outside_interval = intervals ? 0 : -1;
  double sum = 0, sum_squares = 0;
  for (std::size_t n = 0; n < measured.x.size(); ++n) {
    const double at = profile_at(model, measured.x[n]);
    if (!std::isfinite(at)) continue;
    const double d = at - measured.speed[n];
    sum += d;
    sum_squares += d * d;
    ++c.points;
    if (intervals && !(std::abs(d) <= profile_at(model, model.half_width, measured.x[n]))) ++c.points_outside_interval;
  }
  c.rms_difference = c.points ? std::sqrt(sum_squares / c.points) : kNaN;
  c.mean_difference = c.points ? sum / c.points : kNaN;
  c.measured_peak = measured.speed.empty() ? kNaN : *std::max_element(measured.speed.begin(), measured.speed.end());
  const auto peak = std::max_element(model.speed.begin(), model.speed.end());
  c.model_peak = model.speed.empty() ? kNaN : *peak;
  c.model_peak_half_width = intervals && !model.speed.empty() ? model.half_width[static_cast<std::size_t>(peak - model.speed.begin())] : kNaN;
  c.measured_width = half_peak_width(measured);
  c.model_width = half_peak_width(model);
  return c;
}

CampaignFindings published_profile_findings(const CampaignContext& c) {
  document::Section s{"Second published bed: Yue et al. (2020), rectangular spouted bed", {}};
  s.paragraph(c.campaign.description);
  std::vector<results::SpeedProfile> measured;
  try {
    measured = results::read_yue2020_profiles(results::validation_data_folder());
  } catch (const core::InputError& e) {
    s.paragraph(std::string("The measured profiles are not available: ") + e.what());
    return {{std::move(s)}, {}};
  }
  const auto& w = c.profile.statistics_window;
  int shown = 0;
  for (const auto& run : c.profile.runs) {
    if (run.state != "done") continue;
    const auto profiles = profiles_of(run, measured);
    if (std::none_of(profiles.begin(), profiles.end(), [](const auto& p) { return !p.middle.x.empty(); })) continue;
    ++shown;
    s.paragraph(fmt::format("Run `{}`: time-averaged over {:g}-{:g} s, the particle speed as the magnitude of the "
                            "solids-volume-weighted mean velocity (PIV's time-averaged vector), sampled along the "
                            "scene's probe lines at the measured heights.",
                            run.id, w[0], w[1]));
    s.table(comparison_table(profiles));
    s.figure(profiles_figure(c, run, profiles),
             "Time-averaged particle speed across the width at the six measured heights: Yue et al.'s PIV "
             "(points, digitised) and the run at mid-depth (solid) and at the front wall (dashed), shaded over "
             "their 95 % intervals where the run kept them.");
  }
  if (shown == 0) s.paragraph("No finished run wrote the probe lines of the measured heights (line_h015.csv ...).");
  return {{std::move(s)}, {}};
}

}  // namespace cfddem::findings
