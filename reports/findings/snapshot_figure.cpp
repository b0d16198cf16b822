#include "reports/findings/snapshot_figure.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "reports/findings/figure_data.hpp"
#include "reports/results/particle_snapshot.hpp"
#include "studies/plot/gnuplot.hpp"

namespace cfddem::findings {

namespace {

// Up to kSnapshotColumns snapshots spread evenly over the statistics window.
std::vector<results::SnapshotFile> in_window(const std::vector<results::SnapshotFile>& all, double begin, double end) {
  std::vector<results::SnapshotFile> inside;
  for (const auto& s : all) {
    if (s.time >= begin - 1e-9 && s.time <= end + 1e-9) inside.push_back(s);
  }
  if (inside.size() <= kSnapshotColumns) return inside;
  std::vector<results::SnapshotFile> picked;
  for (std::size_t k = 0; k < kSnapshotColumns; ++k) picked.push_back(inside[k * (inside.size() - 1) / (kSnapshotColumns - 1)]);
  return picked;
}

}  // namespace

std::optional<std::filesystem::path> snapshot_figure(const CampaignContext& c, const std::vector<SnapshotRow>& rows) {
  std::string data, panels;
  std::size_t drawn_rows = 0;
  double width = 0.09, height = 0.5;
  // As many columns as the fullest row has snapshots (at most kSnapshotColumns): a short window's
  // three snapshots fill the width instead of half of it.
  std::vector<std::vector<results::SnapshotFile>> picked;
  std::size_t columns = 0;
  for (const auto& row : rows) {
    picked.push_back(in_window(results::particle_snapshots(*row.run), c.profile.statistics_window[0],
                               c.profile.statistics_window[1]));
    columns = std::max(columns, picked.back().size());
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& row = rows[r];
    const auto& shots = picked[r];
    if (shots.empty()) continue;
    const auto size = row.run->scene.at("domain").at("size");
    width = size.at(0).get<double>();
    height = size.at(2).get<double>();
    for (std::size_t k = 0; k < columns; ++k) {
      if (k >= shots.size()) {
        panels += "set multiplot next\n";
        continue;
      }
      std::vector<std::vector<double>> points;
      for (const auto& p : results::read_vtk_points(shots[k].file)) points.push_back({p[0] * 1e3, p[2] * 1e3});
      const std::string name = fmt::format("r{}s{}", drawn_rows, k);
      data += datablock(name, points);
      panels += fmt::format("set title {} font ',10'\nplot ${} using 1:2 with points pt 7 ps 0.15 lc rgb '#1f4e79'\n",
                            plot::gnuplot_string(fmt::format("{}, t = {:.3g} s", row.label, shots[k].time)), name);
    }
    ++drawn_rows;
  }
  if (drawn_rows == 0) return std::nullopt;
  // Only the lower part of a tall box holds the bed: show up to 0.25 m (or the box).
  const double top = std::min(height, 0.25) * 1e3;
  const std::string script =
      data + fmt::format("set size ratio -1\nset xrange [0:{}]\nset yrange [0:{}]\nset xtics {:g}\nunset key\n"
                         "set tics font ',8'\nset multiplot layout {},{} rowsfirst title 'x and z in mm' font ',10'\n",
                         width * 1e3, top, std::max(1.0, std::round(width * 1e3 / 3)), drawn_rows, columns) +
      panels + "unset multiplot\n";
  const std::filesystem::path png = c.figure_name("snapshots");
  // A panel is as tall as its column (1200 pixels over the columns, at most 4 wide) makes the box at equal scales (ratio -1), plus its
  // title and ticks: rows any taller would be empty paper.
  const double panel = (1200.0 / static_cast<double>(std::max<std::size_t>(columns, 4)) - 70) * top / (width * 1e3) + 70;
  plot::render_png(script, png, {1200, static_cast<int>(40 + panel * static_cast<double>(drawn_rows))});
  return png;
}

}  // namespace cfddem::findings
