#include "reports/findings/runs_table.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "reports/findings/figure_data.hpp"

namespace cfddem::findings {

std::string run_variant(const results::RunMetrics& r) {
  return fmt::format("{}{}, {}, {}, {}", r.method, r.clamp ? fmt::format(" (clamp {:g})", *r.clamp) : "",
                     r.interpolation, r.drag_coupling, r.convection);
}

std::string run_states(const results::ProfileResults& p) {
  std::string out = fmt::format("Runs: {} done, {} failed, {} pending", p.count("done"), p.count("failed"), p.count("pending"));
  out += p.under_way.empty() ? "." : fmt::format(" ({} of them under way, with kept seconds).", p.under_way.size());
  for (const auto& r : p.runs) {
    if (r.state == "failed") out += fmt::format(" Failed `{}`: {}.", r.id, r.diagnosis.empty() ? "no diagnosis" : r.diagnosis);
  }
  return out;
}

// An adaptive profile's runs end where their precision targets were met, each at its own time.
std::string runs_window(const CampaignContext& c) {
  const bool adaptive = std::any_of(c.runs.begin(), c.runs.end(), [&](const results::RunMetrics& r) {
    return !c.run_of(r).adaptive.is_null();
  });
  if (c.runs.empty()) return "no run has finished yet";
  if (!adaptive)
    return fmt::format("statistics over {:g}-{:g} s of {:g} s", c.profile.statistics_window[0],
                       c.profile.statistics_window[1], c.profile.duration);
  const auto [shortest, longest] = std::minmax_element(
      c.runs.begin(), c.runs.end(),
      [](const results::RunMetrics& a, const results::RunMetrics& b) { return a.simulated_seconds < b.simulated_seconds; });
  return fmt::format("statistics from {:g} s to each run's end, {:g}-{:g} s simulated", c.profile.statistics_window[0],
                     shortest->simulated_seconds, longest->simulated_seconds);
}

document::Table runs_table(const CampaignContext& c) {
  document::Table t{{"run", "cells", "S_c/d_p", "S_d/S_c", "U [m/s]", "variant", "p 5 mm [Pa]", "p 45 mm [Pa]",
                     "SD p 45 mm [Pa]", "f p 45 mm [Hz]", "local p max [Pa]", "psi_m,max", "eps min",
                     "wall s / sim s"},
                    {},
                    fmt::format("All finished runs of profile {} ({}); f is the mean of the window's segments' "
                                "PSD peaks, the centre the verdicts judge.",
                                c.profile.name, runs_window(c))};
  for (const auto& r : c.runs) {
    t.rows.push_back({"`" + r.id + "`", fmt::format("{}x{}x{}", r.cells[0], r.cells[1], r.cells[2]),
                      number(r.cell_to_particle), number(r.domain_to_cell), number(r.inlet_velocity), run_variant(r),
                      number(r.pressure_5mm_mean), number(r.pressure_45mm_mean), number(r.pressure_45mm_sd),
                      number(r.frequency_centre()), number(r.local_pressure_max), percent(r.psi_m_max),
                      number(r.min_void_fraction), number(r.wall_per_simulated(), 4)});
  }
  return t;
}

}  // namespace cfddem::findings
