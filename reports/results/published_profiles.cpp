#include "reports/results/published_profiles.hpp"

#include <cmath>

#include <fmt/format.h>

#include "studies/signal/time_series.hpp"

namespace cfddem::results {

std::vector<SpeedProfile> read_yue2020_profiles(const std::filesystem::path& validation_data) {
  std::vector<SpeedProfile> out;
  for (const int percent : {15, 30, 45, 60, 75, 80}) {
    SpeedProfile p;
    p.name = fmt::format("h{:03d}", percent);
    p.height_ratio = percent / 100.0;
    const auto column = fmt::format("H/H0={:.2f}", p.height_ratio);
    const auto data = signal::read_csv_columns(validation_data / "yue2020" / ("particle_speed_" + p.name + ".csv"), "x", column);
    for (std::size_t n = 0; n < data.size(); ++n) {
      p.x.push_back(data.time[n] * 1e-3);  // mm in the file
      p.speed.push_back(data.values[n]);
    }
    out.push_back(std::move(p));
  }
  return out;
}

SpeedProfile read_line_speed(const std::filesystem::path& run_folder, const std::string& name, double mid_plane_x) {
  const auto file = run_folder / ("line_" + name + ".csv");
  const auto solids = signal::read_csv_columns(file, "x", "solids_volume_fraction");
  const auto u = signal::read_csv_columns(file, "x", "particle_u_mean");
  const auto v = signal::read_csv_columns(file, "x", "particle_v_mean");
  const auto w = signal::read_csv_columns(file, "x", "particle_w_mean");
  SpeedProfile p;
  p.name = name;
  for (std::size_t n = 0; n < solids.size(); ++n) {
    if (!(solids.values[n] > 0)) continue;
    p.x.push_back(solids.time[n] - mid_plane_x);
    p.speed.push_back(std::sqrt(u.values[n] * u.values[n] + v.values[n] * v.values[n] + w.values[n] * w.values[n]));
  }
  return p;
}

}  // namespace cfddem::results
