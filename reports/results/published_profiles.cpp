#include "reports/results/published_profiles.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "solver/core/csv.hpp"
#include "solver/core/input_error.hpp"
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
  std::ifstream in(file);
  if (!in) throw core::InputError(file.string(), "probe line", "is missing or unreadable");
  std::string line;
  std::getline(in, line);
  const auto header = core::split_csv_record(line, file.string() + ":1");
  const auto index = [&](const std::string& column) -> long {
    const auto at = std::find(header.begin(), header.end(), column);
    return at == header.end() ? -1 : at - header.begin();
  };
  const std::array<std::string, 5> needed{"x", "solids_volume_fraction", "particle_u_mean", "particle_v_mean", "particle_w_mean"};
  std::array<long, 5> columns{};
  for (std::size_t k = 0; k < needed.size(); ++k)
    if ((columns[k] = index(needed[k])) < 0) throw core::InputError(file.string(), needed[k], "is not a column of this probe line");
  const long interval = index("particle_speed_ci");  // absent in lines written before the intervals
  SpeedProfile p;
  p.name = name;
  for (int row = 2; std::getline(in, line); ++row) {
    const auto where = fmt::format("{}:{}", file.string(), row);
    const auto fields = core::split_csv_record(line, where);
    const auto value = [&](long column) {
      if (column >= static_cast<long>(fields.size())) throw core::InputError(where, line, "has too few fields");
      const auto& f = fields[static_cast<std::size_t>(column)];
      double x = 0;
      const auto [end, error] = std::from_chars(f.data(), f.data() + f.size(), x);  // "nan" where no interval
      if (error != std::errc() || end != f.data() + f.size()) throw core::InputError(where, f, "is not a number");
      return x;
    };
    if (!(value(columns[1]) > 0)) continue;  // no particle ever reached the point
    const double u = value(columns[2]), v = value(columns[3]), w = value(columns[4]);
    p.x.push_back(value(columns[0]) - mid_plane_x);
    p.speed.push_back(std::sqrt(u * u + v * v + w * w));
    if (interval >= 0) p.half_width.push_back(value(interval));
  }
  return p;
}

}  // namespace cfddem::results
