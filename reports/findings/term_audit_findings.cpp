#include "reports/findings/term_audit_findings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <fmt/format.h>

#include "reports/findings/figure_data.hpp"
#include "reports/findings/runs_table.hpp"
#include "solver/core/input_error.hpp"
#include "studies/plot/gnuplot.hpp"
#include "studies/signal/time_series.hpp"

namespace cfddem::findings {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The tracked columns, in TrackedTerms order, with the names the tables and figures use.
struct Column {
  const char* name;
  const char* label;
  TermStatistics TrackedTerms::*member;
};
constexpr std::array<Column, 5> kColumns{{
    {"tracked_drag", "drag force / m g", &TrackedTerms::drag},
    {"tracked_pressure_gradient", "pressure-gradient force / m g", &TrackedTerms::pressure_gradient},
    {"tracked_viscous_stress", "viscous-stress force / m g", &TrackedTerms::viscous_stress},
    {"tracked_tangential_torque", "tangential torque / m g r", &TrackedTerms::tangential_torque},
    {"tracked_rolling_torque_per_mu", "rolling torque per unit mu_r / m g r", &TrackedTerms::rolling_torque_per_mu},
}};

double rolling_friction_of(const results::RunResult& run) {
  const auto& contact = run.scene.value("contact", nlohmann::json::object());
  return contact.value("rolling_friction", 0.0);
}

// The tracked columns of a run's series.csv over the window; empty when the run tracked no particle.
std::vector<signal::TimeSeries> tracked_series(const results::RunResult& run, double begin, double end) {
  std::vector<signal::TimeSeries> out;
  try {
    for (const auto& c : kColumns)
      out.push_back(signal::window(signal::read_csv_columns(run.folder / "series.csv", "time", c.name), begin, end));
  } catch (const core::InputError&) {
    return {};
  }
  return out;
}

TrackedTerms terms_of(const std::vector<signal::TimeSeries>& series) {
  TrackedTerms t;
  for (std::size_t i = 0; i < kColumns.size(); ++i) t.*(kColumns[i].member) = term_statistics(series[i].values);
  return t;
}

document::Table terms_table(const TrackedTerms& t) {
  document::Table table{{"term", "mean", "max"}, {}, "Magnitudes on the tracked particle over the statistics window."};
  for (const auto& c : kColumns) table.rows.push_back({c.label, number((t.*c.member).mean), number((t.*c.member).max)});
  return table;
}

document::Table verdict_table(const std::vector<TermVerdict>& verdicts) {
  document::Table table{{"term", "against", "ratio of means", "verdict"}, {},
                        fmt::format("A term can be dropped when the ratio is below {:g}.", kDroppableRatio)};
  for (const auto& v : verdicts)
    table.rows.push_back({v.term, v.against, number(v.ratio), v.droppable ? "drop" : "keep"});
  return table;
}

// Fig. A1 analog: the normalised fluid forces over the window, log y (zeros are left out).
std::string forces_figure(const CampaignContext& c, const std::vector<signal::TimeSeries>& series) {
  std::vector<std::vector<double>> rows;
  for (std::size_t n = 0; n < series[0].size(); ++n) {
    std::vector<double> row{series[0].time[n]};
    for (int k = 0; k < 3; ++k) row.push_back(series[k].values[n] > 0 ? series[k].values[n] : kNaN);
    rows.push_back(std::move(row));
  }
  const auto png = c.figure_name("term_audit_forces");
  plot::render_png(datablock("terms", rows) +
                       "set xlabel 't [s]'\nset ylabel 'force / m g'\nset logscale y\nset format y '10^{%L}'\n"
                       "set grid\nset key outside top center horizontal\n"
                       "plot $terms using 1:2 with lines lw 1.5 title 'drag', "
                       "'' using 1:3 with lines lw 1.5 title 'pressure gradient', "
                       "'' using 1:4 with lines lw 1.5 title 'viscous stress'\n",
                   png);
  return png;
}

// Fig. B1 analog: the tangential torque and the rolling torque at each seed mu_r, log y (points: a
// particle out of contact has neither, and those samples are left out).
std::string torques_figure(const CampaignContext& c, const std::vector<signal::TimeSeries>& series) {
  const auto positive = [](double v) { return v > 0 ? v : kNaN; };
  std::vector<std::vector<double>> rows;
  for (std::size_t n = 0; n < series[3].size(); ++n) {
    std::vector<double> row{series[3].time[n], positive(series[3].values[n])};
    for (const double mu_r : kSeedRollingCoefficients) row.push_back(positive(mu_r * series[4].values[n]));
    rows.push_back(std::move(row));
  }
  std::string plot = "plot $torques using 1:2 with points pt 7 ps 0.6 title 'tangential'";
  for (std::size_t k = 0; k < kSeedRollingCoefficients.size(); ++k)
    plot += fmt::format(", '' using 1:{} with points pt {} ps 0.6 title 'rolling, mu_r {:g}'", k + 3, 4 + 2 * k,
                        kSeedRollingCoefficients[k]);
  const auto png = c.figure_name("term_audit_torques");
  plot::render_png(datablock("torques", rows) +
                       "set xlabel 't [s]'\nset ylabel 'torque / m g r'\nset logscale y\nset format y '10^{%L}'\n"
                       "set grid\nset key outside top center horizontal\n" + plot + "\n",
                   png);
  return png;
}

// The bed with and without rolling resistance: mean pressures and bed height per mu_r.
document::Table bed_table(const CampaignContext& c) {
  document::Table table{{"mu_r", "p 5 mm mean [Pa]", "p 45 mm mean [Pa]", "p 45 mm SD [Pa]", "bed height [m]"}, {},
                        "Each finished run; rolling resistance turned on in the engine where mu_r > 0."};
  for (const auto& run : c.profile.runs) {
    if (run.state != "done") continue;
    const auto m = std::find_if(c.runs.begin(), c.runs.end(), [&](const auto& r) { return r.id == run.id; });
    if (m == c.runs.end()) continue;
    table.rows.push_back({number(rolling_friction_of(run)), number(m->pressure_5mm_mean, 4),
                          number(m->pressure_45mm_mean, 4), number(m->pressure_45mm_sd), number(m->bed_height_mean)});
  }
  return table;
}

}  // namespace

TermStatistics term_statistics(const std::vector<double>& values) {
  if (values.empty()) return {kNaN, kNaN};
  const double sum = std::accumulate(values.begin(), values.end(), 0.0);
  return {sum / static_cast<double>(values.size()), *std::max_element(values.begin(), values.end())};
}

TermVerdict verdict(const std::string& term, const std::string& against, double ratio) {
  const bool known = std::isfinite(ratio);
  const bool droppable = known && ratio < kDroppableRatio;
  std::string line = known ? fmt::format("the {} is {:.1e} of {}: {}", term, ratio, against,
                                         droppable ? "the scene can drop it" : "keep it")
                           : fmt::format("the {} cannot be compared: no {} in the window; keep it", term, against);
  return {term, against, ratio, droppable, std::move(line)};
}

std::vector<TermVerdict> audit_verdicts(const TrackedTerms& t) {
  const auto ratio = [](double term, double against) { return against > 0 ? term / against : kNaN; };
  std::vector<TermVerdict> out{
      verdict("viscous-stress force", "drag", ratio(t.viscous_stress.mean, t.drag.mean)),
      verdict("viscous-stress force", "the pressure-gradient force",
              ratio(t.viscous_stress.mean, t.pressure_gradient.mean))};
  for (const double mu_r : kSeedRollingCoefficients) {
    out.push_back(verdict(fmt::format("rolling-resistance torque at mu_r {:g}", mu_r), "the tangential torque",
                          ratio(mu_r * t.rolling_torque_per_mu.mean, t.tangential_torque.mean)));
  }
  return out;
}

CampaignFindings term_audit_findings(const CampaignContext& c) {
  document::Section s{"Term audit (Appendices A and B)", {}};
  s.paragraph(c.campaign.description);
  const auto& w = c.profile.statistics_window;
  // The audit reads the run without rolling resistance: its contact torque is the tangential torque alone.
  const auto audited = std::find_if(c.profile.runs.begin(), c.profile.runs.end(), [&](const auto& r) {
    return r.state == "done" && rolling_friction_of(r) == 0.0 && !tracked_series(r, w[0], w[1]).empty();
  });
  if (audited == c.profile.runs.end()) {
    s.paragraph("No finished run without rolling resistance tracked a particle (scene `probes.tracked_particle`).");
    return {{std::move(s)}, {}};
  }
  const auto series = tracked_series(*audited, w[0], w[1]);
  const auto terms = terms_of(series);
  const auto verdicts = audit_verdicts(terms);
  const auto tracked = audited->scene.value("probes", nlohmann::json::object()).value("tracked_particle", nlohmann::json());
  s.paragraph(fmt::format("Run `{}`, particle {} of the bed, {} samples from {:g} to {:g} s.", audited->id,
                          tracked.dump(), series[0].size(), w[0], w[1]));
  s.table(terms_table(terms));
  s.table(verdict_table(verdicts));
  for (const auto& v : verdicts) s.paragraph("Verdict: " + v.line + ".");
  if (series[0].size() >= 2) {
    s.figure(forces_figure(c, series),
             "Normalised fluid forces on the tracked particle (the seed's Fig. A1 analog; the seed found the "
             "viscous-stress force of order 1e-4 of the others).");
  }
  if (series[3].size() >= 2) {
    s.figure(torques_figure(c, series),
             "Torques on the tracked particle without rolling resistance: tangential, and Eq. B1 at the seed's three "
             "mu_r (the seed's Fig. B1 analog).");
  }
  s.table(bed_table(c));
  return {{std::move(s)}, {}};
}

}  // namespace cfddem::findings
