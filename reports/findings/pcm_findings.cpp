#include "reports/findings/pcm_findings.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "reports/findings/figure_data.hpp"
#include "reports/findings/runs_table.hpp"
#include "studies/plot/figure_number.hpp"
#include "studies/plot/gnuplot.hpp"

namespace cfddem::findings {

namespace {

std::string pcm_figure_script(const std::vector<PcmPoint>& points, const analysis::CriticalRatio& found) {
  std::vector<std::vector<double>> rows;
  for (const auto& p : points) rows.push_back({p.cell_to_particle, p.chi, 100 * p.psi_pcm, 100 * p.psi_exact});
  std::string s = datablock("pcm", rows);
  const auto seed = seed_value(Criterion::pcm);
  s += fmt::format(
      "set xlabel 'S_c/d_p'\nset ylabel '{{/Symbol c}} = p_{{max,PCM}} / p_{{max,exact}}'\nset y2label '{{/Symbol y}}_{{m,max}} [%]'\n"
      "set logscale y2\nset format y2 '10^{{%L}}'\nset y2tics\nset ytics nomirror\nset grid\nset key top right\n"
      "set object 1 rect from {},graph 0 to {},graph 1 fc rgb '#bbbbbb' fs solid 0.6 noborder behind\n"
      "set label 1 'seed {} ± {}' at {},graph 0.95 left tc rgb 'gray30'\n",
      seed.low(), seed.high(), plot::figure_number(seed.value), plot::figure_number(seed.band), seed.high() + 0.05);
  if (found.found) {
    s += fmt::format("set object 2 rect from {},graph 0 to {},graph 1 fc rgb '#9ecae1' fs transparent solid 0.35 noborder behind\n"
                     "set label 2 'measured {} ± {}' at {},graph 0.88 left tc rgb '#08519c'\n",
                     found.last_failing, found.first_passing, plot::figure_number(found.value, found.uncertainty),
                     plot::figure_number(found.uncertainty, found.uncertainty), found.first_passing + 0.05);
  }
  // The seed's figures (solver/README.md section 1): psi_m,max up to 30 % at 2.38, below 0.001 % from 3.82.
  s += "$seed << EOD\n2.38 30\nEOD\n$seedlow << EOD\n3.82 0.001\n7.41 0.001\nEOD\n";
  s += "plot $pcm using 1:2 with linespoints pt 7 lw 2 title '{/Symbol c}', "
       "'' using 1:3 axes x1y2 with linespoints pt 5 lw 2 title '{/Symbol y}_{m,max} PCM', "
       "'' using 1:4 axes x1y2 with linespoints pt 4 dt 2 title '{/Symbol y}_{m,max} exact', "
       "$seed using 1:2 axes x1y2 with points pt 3 ps 2 lc rgb 'black' title 'seed {/Symbol y}_{m,max} PCM at 2.38', "
       "$seedlow using 1:2 axes x1y2 with lines lw 2 dt 3 lc rgb 'black' title 'seed: below 0.001 % from 3.82'\n";
  return s;
}

document::Table pcm_table(const std::vector<PcmPoint>& points) {
  document::Table t{{"S_c/d_p", "cells", "U [m/s]", "p_max PCM [Pa]", "p_max exact [Pa]", "chi", "chi of 99.5 % quantiles",
                     "psi_m,max PCM", "psi_m,max exact", "verdict"},
                    {},
                    "chi and psi_m,max per grid (seed at 2.38: local pressure peaks up to 2491 Pa, psi_m,max up to 30 %; "
                    "chi near 1 and psi_m,max below 0.001 % from 3.82). Beside the seed's chi of maxima, which grow "
                    "with the window, the ratio of the 99.5 % quantiles with the interval their 95 % block-bootstrap "
                    "intervals bound it to; the verdict judges chi on that interval (the seed's chi where there is none)."};
  for (const auto& p : points) {
    const std::string chi_q = std::isfinite(p.chi_quantile)
                                  ? fmt::format("{} [{}, {}]", number(p.chi_quantile), number(p.chi_quantile_lower),
                                                number(p.chi_quantile_upper))
                                  : "n/a";
    t.rows.push_back({number(p.cell_to_particle), fmt::format("{}x{}x{}", p.cells[0], p.cells[1], p.cells[2]),
                      number(p.inlet_velocity), number(p.peak_pcm, 4), number(p.peak_exact, 4), number(p.chi), chi_q,
                      percent(p.psi_pcm), percent(p.psi_exact), std::string(analysis::to_string(p.verdict))});
  }
  return t;
}

}  // namespace

// The a-priori packed-bed estimate (cfddem-study's packed_bed_check.json) beside what the runs
// measured: does the shortcut predict the dynamic criterion?
std::string apriori_paragraph(const nlohmann::json& check, const analysis::CriticalRatio& found) {
  const auto n = check.at("grids").size();
  if (!check.contains("critical_cell_to_particle"))
    return fmt::format("A-priori check of the packed bed (cfddem-advise packed-bed rule, {} grids): {}.", n,
                       check.value("note", std::string("no critical ratio")));
  const double a = check.at("critical_cell_to_particle").at("value").get<double>();
  const double u = check.at("critical_cell_to_particle").at("uncertainty").get<double>();
  std::string s = fmt::format("A-priori check of the packed bed the runs start from ({} grids, no CFD; {}): PCM harmless "
                              "from S_c/d_p {:.3g} +- {:.2g}.",
                              n, check.value("rule", std::string()), a, u);
  if (!found.found) return s + " The runs bracket no dynamic criterion to compare it with.";
  const double gap = std::abs(a - found.value), allowed = std::hypot(u, found.uncertainty);
  if (gap <= 1e-9 * std::abs(found.value))
    return s + fmt::format(" The runs measure {:.3g} +- {:.2g}, the same bracket: on these grids the shortcut and the "
                           "runs agree.",
                           found.value, found.uncertainty);
  return s + fmt::format(" The runs measure {:.3g} +- {:.2g}: the estimate is {:.2g} {} ({:.2g} combined), {}.", found.value,
                         found.uncertainty, gap, a < found.value ? "lower" : "higher", allowed,
                         gap <= allowed ? "within the combined uncertainty" : "outside the combined uncertainty");
}

CampaignFindings pcm_critical_findings(const CampaignContext& c) {
  const auto points = pcm_points(c.runs);
  std::vector<analysis::SweepPoint> sweep;
  for (const auto& p : points) sweep.push_back({p.cell_to_particle, p.verdict});
  const auto found = analysis::critical_ratio(sweep);
  document::Section s{"PCM against the exact method (seed Fig. 4)", {}};
  s.paragraph(c.campaign.description);
  s.table(pcm_table(points));
  if (c.profile.apriori_check.is_object()) s.paragraph(apriori_paragraph(c.profile.apriori_check, found));
  if (!points.empty()) {
    const auto png = c.figure_name("chi_psi");
    plot::render_png(pcm_figure_script(points, found), png);
    s.figure(png, "chi (left) and psi_m,max (right, log) against S_c/d_p; grey: the seed's critical 3.82 +- 0.02; "
                  "blue: the interval this sweep brackets.");
  }
  CampaignFindings out;
  out.sections.push_back(std::move(s));
  out.critical.push_back({Criterion::pcm, "(S_c/d_p)_PCM", found, pcm_rule(), c.campaign_label(), c.profile.name});
  return out;
}

}  // namespace cfddem::findings
