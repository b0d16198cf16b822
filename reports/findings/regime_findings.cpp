#include <map>

#include <fmt/format.h>

#include "reports/findings/figure_data.hpp"
#include "reports/findings/pcm_findings.hpp"
#include "studies/plot/figure_number.hpp"
#include "studies/plot/gnuplot.hpp"

namespace cfddem::findings {

namespace {

std::string regimes_script(const std::map<double, std::vector<PcmPoint>>& by_velocity) {
  std::string s, plot = "plot ";
  int i = 0;
  for (const auto& [u, points] : by_velocity) {
    std::vector<std::vector<double>> rows;
    for (const auto& p : points) rows.push_back({p.cell_to_particle, 100 * p.psi_pcm});
    s += datablock(fmt::format("u{}", i), rows);
    plot += fmt::format("{}$u{} using 1:2 with linespoints pt {} lw 2 title 'U = {:g} m/s'", i ? ", " : "", i, 5 + i, u);
    ++i;
  }
  const auto seed = seed_value(Criterion::pcm);
  s += fmt::format("set xlabel 'S_c/d_p'\nset ylabel '{{/Symbol y}}_{{m,max}} [%]'\nset logscale y\nset format y '10^{{%L}}'\n"
                   "set grid\nset object 1 rect from {},graph 0 to {},graph 1 fc rgb '#bbbbbb' fs solid 0.6 noborder behind\n"
                   "set arrow 1 from graph 0,first {} to graph 1,first {} nohead dt 2 lc rgb 'gray40'\n",
                   seed.low(), seed.high(), 100 * kPsiAcceptable, 100 * kPsiAcceptable);
  plot += fmt::format(", NaN with filledcurves fc rgb '#bbbbbb' title 'seed (S_c/d_p)_{{PCM}} {} ± {}'"
                      ", NaN with lines dt 2 lc rgb 'gray40' title '{{/Symbol y}}_{{m,max}} = {} % (acceptable below)'",
                      plot::figure_number(seed.value), plot::figure_number(seed.band), plot::figure_number(100 * kPsiAcceptable));
  return s + "set key bottom left box opaque\n" + plot + "\n";
}

}  // namespace

CampaignFindings flow_regime_findings(const CampaignContext& c) {
  const auto all_points = pcm_points(c.runs);
  std::map<double, std::vector<PcmPoint>> by_velocity;
  for (const auto& p : all_points) by_velocity[p.inlet_velocity].push_back(p);
  const auto rule = pcm_rule(all_points);
  CampaignFindings out;
  document::Section s{fmt::format("psi_m,max in {} flow regime{} (seed Fig. 5: four)", by_velocity.size(),
                                  by_velocity.size() == 1 ? "" : "s"),
                      {}};
  s.paragraph(c.campaign.description);
  document::Table t{{"U [m/s]", "S_c/d_p swept", "psi_m,max PCM", "critical S_c/d_p"}, {}, rule + "."};
  for (const auto& [u, points] : by_velocity) {
    std::vector<analysis::SweepPoint> sweep;
    std::string ratios, psis;
    for (const auto& p : points) {
      sweep.push_back({p.cell_to_particle, p.verdict});
      ratios += (ratios.empty() ? "" : ", ") + number(p.cell_to_particle);
      psis += (psis.empty() ? "" : ", ") + percent(p.psi_pcm);
    }
    const auto found = analysis::critical_ratio(sweep);
    t.rows.push_back({number(u), ratios, psis,
                      found.found ? fmt::format("{:.2f} +- {:.2f}", found.value, found.uncertainty) : found.note});
    out.critical.push_back({Criterion::pcm, fmt::format("(S_c/d_p)_PCM at {:g} m/s", u), found, rule,
                            c.campaign_label(), c.profile.name});
  }
  s.table(std::move(t));
  if (!by_velocity.empty()) {
    const auto png = c.figure_name("psi_regimes");
    plot::render_png(regimes_script(by_velocity), png);
    s.figure(png, "psi_m,max of PCM against S_c/d_p per inlet velocity (log); dashed: the 1 % acceptance line; "
                  "grey: the seed's 3.82 +- 0.02.");
  }
  out.sections.push_back(std::move(s));
  return out;
}

}  // namespace cfddem::findings
