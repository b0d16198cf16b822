#include "reports/findings/resolution_findings.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "reports/findings/convergence_table.hpp"
#include "reports/findings/validation_table.hpp"
#include "reports/findings/figure_data.hpp"
#include "reports/findings/pressure_traces.hpp"
#include "reports/findings/snapshot_figure.hpp"
#include "studies/analysis/equivalence.hpp"
#include "studies/plot/figure_number.hpp"
#include "studies/plot/gnuplot.hpp"
#include "studies/signal/time_series.hpp"

namespace cfddem::findings {

namespace {

using criteria::matches;
using criteria::Reference;

// The runs' pressure series 45 mm up over their statistics windows, for pressure_traces_script.
std::vector<PressureTrace> pressure_traces(const CampaignContext& c, const std::vector<const results::RunMetrics*>& runs,
                                           bool by_domain) {
  std::vector<PressureTrace> traces;
  for (const auto* r : runs) {
    if (!std::isfinite(r->pressure_45mm_mean)) continue;  // a scene without the 45 mm probe
    const auto series = signal::read_csv_columns(c.run_of(*r).folder / "series.csv", "time", "pressure_z45mm");
    traces.push_back({fmt::format("{} = {:.3g}", by_domain ? "S_d/S_c" : "S_c/d_p",
                                  by_domain ? r->domain_to_cell : r->cell_to_particle),
                      signal::window(series, r->statistics_window[0], r->statistics_window[1])});
  }
  return traces;
}

// SD and dominant frequency against the swept ratio, with the experiment's and the seed's
// critical value drawn in.
std::string measures_script(const CampaignContext& c, const std::vector<const results::RunMetrics*>& runs, bool by_domain) {
  std::vector<std::vector<double>> rows;
  for (const auto* r : runs) {
    rows.push_back({by_domain ? r->domain_to_cell : r->cell_to_particle, r->pressure_45mm_sd, r->frequency_centre(),
                    r->pressure_45mm_sd_half_width, r->pressure_frequency_half_width});
  }
  const auto seed = seed_value(by_domain ? Criterion::domain_resolution : Criterion::lower);
  std::string s = datablock("runs", rows);
  s += fmt::format("set xlabel '{}'\nset ylabel 'SD of p 45 mm [Pa]'\nset y2label 'dominant frequency [Hz]'\n"
                   "set y2tics\nset ytics nomirror\nset grid\nset key outside bottom center horizontal\n"
                   "set object 1 rect from {},graph 0 to {},graph 1 fc rgb '#bbbbbb' fs solid 0.6 noborder behind\n",
                   by_domain ? "S_d/S_c" : "S_c/d_p", seed.low(), seed.high());
  const bool any_frequency = std::any_of(runs.begin(), runs.end(), [](auto* r) { return std::isfinite(r->pressure_frequency.value); });
  std::string plot = fmt::format("plot $runs using 1:2 with lines lw 2 lc 1 notitle, '' using 1:2:4 with yerrorbars pt 7 lc 1 "
                                 "title 'SD (95 % interval)', '' using 1:3 axes x1y2 with lines lw 2 lc 2 notitle, "
                                 "'' using 1:3:5 axes x1y2 with yerrorbars pt 5 lc 2 title '{}'",
                                 any_frequency ? "frequency (95 % interval)" : "frequency (no window resolves one)");
  plot += fmt::format(", NaN with filledcurves fc rgb '#bbbbbb' title 'seed {} {} ± {}'", by_domain ? "(S_d/S_c)_{DR}" : "(S_c/d_p)_{min}",
                      plot::figure_number(seed.value), plot::figure_number(seed.band));
  // With no frequency of its own the right axis would span the experiment's one value: give it room.
  if (!any_frequency && c.experiment)
    s += fmt::format("set y2range [{}:{}]\n", 0.5 * c.experiment->frequency_estimate.value, 1.5 * c.experiment->frequency_estimate.value);
  if (c.experiment) {
    // The experiment's 95 % intervals as bands: the SD's on the left axis, the frequency's hatched on the right.
    const auto& sd = c.experiment->sd_estimate;
    const auto& f = c.experiment->frequency_estimate;
    s += fmt::format("set object 2 rect from graph 0,first {} to graph 1,first {} fc rgb 'black' fs transparent solid 0.08 "
                     "noborder behind\nset object 3 rect from graph 0,second {} to graph 1,second {} fc rgb 'gray80' fs "
                     "transparent pattern 4 noborder behind\n",
                     sd.value - sd.half_width(), sd.value + sd.half_width(), f.value - f.half_width(), f.value + f.half_width());
    plot += fmt::format(", {} with lines dt 2 lw 2 lc rgb 'black' title 'experiment SD (band: 95 %)', {} axes x1y2 with lines "
                        "dt 3 lw 2 lc rgb 'gray30' title 'experiment frequency (hatched: 95 %)'",
                        sd.value, f.value);
  }
  return s + plot + "\n";
}

CampaignFindings resolution_findings(const CampaignContext& c, bool by_domain) {
  std::vector<const results::RunMetrics*> runs;
  for (const auto& r : c.runs) runs.push_back(&r);
  const auto ratio = [&](const results::RunMetrics* r) { return by_domain ? r->domain_to_cell : r->cell_to_particle; };
  std::sort(runs.begin(), runs.end(), [&](auto* a, auto* b) { return ratio(a) > ratio(b); });
  CampaignFindings out;
  document::Section s{by_domain ? "Domain resolution S_d/S_c (seed Figs. 6-8)" : "Lower limit of S_c/d_p (seed Figs. 9-10)", {}};
  s.paragraph(c.campaign.description);
  if (runs.empty()) {
    s.paragraph("No finished runs.");
    out.sections.push_back(std::move(s));
    return out;
  }
  std::optional<Reference> experiment;
  if (c.experiment) {
    experiment = criteria::experiment_reference(*c.experiment);
    const auto& e = *c.experiment;
    s.paragraph(fmt::format("Experiment (digitised, 45 mm, a {:.1f} s trace): SD {} Pa, dominant frequency {} Hz (95 %; the "
                            "mean of {} segment peaks, as for the runs; the trace's Welch peak {:.2f} Hz, the published "
                            "spectrum's {:.2f} Hz).",
                            e.relative_pressure.time.back() - e.relative_pressure.time.front(),
                            with_interval(e.sd_estimate.value, e.sd_estimate.half_width()),
                            with_interval(e.frequency_estimate.value, e.frequency_estimate.half_width()),
                            e.frequency_estimate.effective_samples, e.trace_frequency, e.spectrum_peak_frequency));
    if (!by_domain) {
      s.paragraph(fmt::format("The seed judged this limit against the experiment. Its frequency is known to +-{:.0f} % "
                              "here, against a tolerance of {:.0f} %: no grid could pass on it, however long it ran. The "
                              "sweep is judged against its own coarsest grid, the one that averages over the most "
                              "particles; the last column checks each grid, that reference first, against the experiment.",
                              100 * e.frequency_estimate.half_width() / e.frequency_estimate.value,
                              100 * criteria::kFrequencyTolerance));
    }
  }
  // Beside the judge, the sweep's own grid of least doubt: the finest for domain resolution, the
  // coarsest for the lower limit.
  const Reference own = by_domain ? criteria::finest_reference(runs) : criteria::coarsest_reference(runs);
  const Reference judge = criteria::judging_reference(by_domain, runs);
  document::Table t{{by_domain ? "S_d/S_c" : "S_c/d_p", "cells", "SD p 45 mm [Pa]", "f p 45 mm [Hz]", "PSD peak [Hz]", "bin [Hz]",
                     "mean p 45 mm [Pa]", "bed height [mm]", by_domain ? "vs finest" : "vs coarsest", "vs experiment"},
                    {}, "A run " + criteria::resolution_rule(judge) + "; the sweep's critical ratio uses that column. SD and mean with their 95 % "
                        "intervals (autocorrelation-corrected, studies/signal); f is the mean of the window's segments' peaks with "
                        "the 95 % interval of their spread, what the verdicts compare; the PSD peak is the whole window's "
                        "Welch peak, whose bin is given."};
  std::vector<analysis::SweepPoint> sweep;
  for (const auto* r : runs) {
    sweep.push_back({ratio(r), matches(*r, judge)});
    t.rows.push_back({number(ratio(r)), fmt::format("{}x{}x{}", r->cells[0], r->cells[1], r->cells[2]),
                      with_interval(r->pressure_45mm_sd, r->pressure_45mm_sd_half_width),
                      with_interval(r->frequency_centre(), r->pressure_frequency_half_width),
                      number(r->pressure_frequency.value),
                      number(r->pressure_frequency.resolution, 2),
                      with_interval(r->pressure_45mm_mean, r->pressure_45mm_mean_half_width), number(1e3 * r->bed_height_mean),
                      r == own.run ? std::string("reference") : std::string(analysis::to_string(matches(*r, own))),
                      experiment ? std::string(analysis::to_string(matches(*r, *experiment))) : "n/a"});
  }
  s.table(std::move(t));
  if (auto gci = grid_convergence_table(runs)) s.table(std::move(*gci));
  // The validation takes the finest grid as the model's answer: while the planned one is not done,
  // the finest finished grid may be a coarse one that does not even fluidise.
  const auto waiting = criteria::reference_not_finished(c.profile, by_domain);
  if (c.experiment && by_domain && !waiting)
    if (auto validation = validation_table(runs, *c.experiment)) s.table(std::move(*validation));
  const auto png = c.figure_name("traces");
  const auto traces = pressure_traces(c, runs, by_domain);
  const int drawn = static_cast<int>(traces.size()) + (c.experiment ? 1 : 0);
  plot::render_png(pressure_traces_script(traces, c.experiment ? std::optional(c.experiment->relative_pressure) : std::nullopt),
                   png, {1100, std::max(900, 250 + 110 * drawn)});
  s.figure(png, fmt::format("Relative pressure 45 mm above the distributor over the last {:g} s of each run's statistics "
                            "window (about the window's mean), one trace per grid (seed Fig. 8/10 analog); the "
                            "experiment's 3 s trace on top.",
                            kTraceSeconds));
  std::vector<SnapshotRow> snapshot_rows;
  for (const auto* r : runs) {
    snapshot_rows.push_back({fmt::format("{} {:.3g}", by_domain ? "S_d/S_c" : "S_c/d_p", ratio(r)), &c.run_of(*r)});
  }
  if (const auto snapshots = snapshot_figure(c, snapshot_rows)) {
    s.figure(*snapshots, fmt::format("Particle positions seen from the front (x against z, mm), one row per grid, at times "
                               "across the statistics window (seed Fig. {} analog).", by_domain ? 6 : 9));
  }
  const auto measures_png = c.figure_name("sd_frequency");
  plot::render_png(measures_script(c, runs, by_domain), measures_png);
  s.figure(measures_png, fmt::format("SD and dominant frequency of the pressure 45 mm up against {}; dashed and dotted: the "
                                     "experiment, with its 95 % intervals as a band and a hatched band; "
                                     "grey: the seed's critical value and band (frequencies only where the window resolves them).",
                                     by_domain ? "S_d/S_c" : "S_c/d_p"));
  auto found = analysis::critical_ratio(sweep);
  if (waiting) {
    found = analysis::CriticalRatio{};
    found.note = *waiting;
    s.paragraph("No critical ratio yet: " + *waiting + "; the verdicts above are against the finished runs' own " +
                (by_domain ? "finest grid, and the validation against the experiment waits for it too." : "coarsest grid."));
  }
  // While the planned reference waits, the finished grid the table judges by is not the one the
  // critical ratio will be judged by.
  Reference planned = judge;
  planned.name = fmt::format("the planned {} grid (once it has finished)", by_domain ? "finest" : "coarsest");
  out.critical.push_back({by_domain ? Criterion::domain_resolution : Criterion::lower,
                          by_domain ? "(S_d/S_c)_DR" : "(S_c/d_p)_CFD-DEM", found,
                          criteria::resolution_rule(waiting ? planned : judge), c.campaign_label(), c.profile.name});
  out.sections.push_back(std::move(s));
  return out;
}

}  // namespace

CampaignFindings domain_resolution_findings(const CampaignContext& c) { return resolution_findings(c, true); }
CampaignFindings lower_limit_findings(const CampaignContext& c) { return resolution_findings(c, false); }

}  // namespace cfddem::findings
