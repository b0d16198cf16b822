#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "reports/findings/campaign_findings.hpp"
#include "reports/findings/figure_data.hpp"
#include "reports/findings/runs_table.hpp"
#include "studies/plot/gnuplot.hpp"

namespace cfddem::findings {

namespace {

// Labels above and right of their points, except where another point sits to the right within the
// label's length at about the same height (a factor 2 in error): then below and right, so the two
// names do not run into each other. A name's length is about 1.5 % of the cost range per character
// in the 1100-pixel figure.
std::string point_labels(const std::vector<std::vector<double>>& rows, const std::vector<std::string>& names) {
  double lo = rows.empty() ? 0 : rows.front()[0], hi = lo;
  for (const auto& r : rows) lo = std::min(lo, r[0]), hi = std::max(hi, r[0]);
  std::string out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double near = 0.015 * static_cast<double>(names[i].size()) * std::max(hi - lo, 1e-9);
    const bool crowded = std::any_of(rows.begin(), rows.end(), [&](const auto& o) {
      return o[0] > rows[i][0] && o[0] - rows[i][0] < near && std::abs(std::log10(o[1] / rows[i][1])) < std::log10(2.0);
    });
    out += fmt::format("set label {} {} at {},{} left offset 0.6,{} font ',9'\n", i + 1, plot::gnuplot_string(names[i]),
                       rows[i][0], rows[i][1], crowded ? -0.9 : 0.4);
  }
  return out;
}

bool is_reference(const results::RunMetrics& r) {
  return r.method == "exact" && r.interpolation == "cell_gradient" && r.drag_coupling == "semi_implicit";
}

// The largest relative deviation of mean pressure, pressure SD and (where resolved) frequency.
double deviation(const results::RunMetrics& r, const results::RunMetrics& ref) {
  double d = std::max(std::abs(r.pressure_45mm_mean / ref.pressure_45mm_mean - 1),
                      std::abs(r.pressure_45mm_sd / ref.pressure_45mm_sd - 1));
  if (std::isfinite(r.pressure_frequency.value) && std::isfinite(ref.pressure_frequency.value)) {
    d = std::max(d, std::abs(r.pressure_frequency.value / ref.pressure_frequency.value - 1));
  }
  return d;
}

}  // namespace

CampaignFindings speed_error_findings(const CampaignContext& c) {
  document::Section s{"Speed against error", {}};
  s.paragraph(c.campaign.description);
  const auto ref = std::find_if(c.runs.begin(), c.runs.end(), is_reference);
  if (ref == c.runs.end()) {
    s.paragraph("No finished exact / cell_gradient / semi_implicit run to measure errors against.");
    return {{std::move(s)}, {}};
  }
  document::Table t{{"variant", "wall s / sim s", "cost vs reference", "SIMPLE it. / step", "p 45 mm mean [Pa]", "SD [Pa]", "f [Hz]",
                     "mean dev.", "SD dev.", "largest dev.", "psi_m,max"},
                    {},
                    "Deviations relative to " + run_variant(*ref) +
                        " on the same grid; frequencies only where the window resolves them. Cost: wall time over "
                        "the run's own DEM wall time (the same DEM work in every run), relative to the reference's, "
                        "so that runs sharing the machine unevenly still compare."};
  std::vector<std::vector<double>> rows;
  std::vector<std::string> names;
  for (const auto& r : c.runs) {
    const double dev = deviation(r, *ref);
    const double cost = r.wall_per_dem() / ref->wall_per_dem();
    t.rows.push_back({run_variant(r), number(r.wall_per_simulated(), 4), number(cost), number(r.iterations_per_step), number(r.pressure_45mm_mean, 4),
                      number(r.pressure_45mm_sd), number(r.pressure_frequency.value),
                      percent(r.pressure_45mm_mean / ref->pressure_45mm_mean - 1), percent(r.pressure_45mm_sd / ref->pressure_45mm_sd - 1),
                      percent(dev), percent(r.psi_m_max)});
    rows.push_back({std::isfinite(cost) ? cost : r.wall_per_simulated(), 100 * dev});
    names.push_back(r.method + (r.interpolation == "trilinear" ? " trilinear" : "") +
                    (r.drag_coupling == "explicit" ? " explicit" : ""));
  }
  s.table(std::move(t));
  for (auto& row : rows) row[1] = std::max(row[1], 0.05);  // the reference sits at 0 on a log axis
  const std::string labels = point_labels(rows, names);
  const auto png = c.figure_name("speed_error");
  plot::render_png(datablock("runs", rows) + labels +
                       "set xlabel 'cost relative to the reference (wall time / DEM wall time)'\nset ylabel 'largest deviation from the reference [%]'\n"
                       "set logscale y\nset grid\nunset key\nplot $runs using 1:2 with points pt 7 ps 1.6\n",
                   png);
  s.figure(png, "Cost against error per variant (the reference is drawn at 0.05 %).");
  return {{std::move(s)}, {}};
}

}  // namespace cfddem::findings
