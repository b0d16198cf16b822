#include "reports/findings/under_way_table.hpp"

#include <fmt/format.h>

#include "reports/findings/figure_data.hpp"
#include "reports/results/under_way_readings.hpp"
#include "solver/core/input_error.hpp"

namespace cfddem::findings {

namespace {

// The planned grid ("33 x 3 x 183", S_c/d_p, S_d/S_c), or dashes for a run of no grid axis.
std::vector<std::string> grid_cells(const nlohmann::json& parameters) {
  const auto g = results::planned_grid(parameters);
  if (!g) return {"-", "-", "-"};
  return {fmt::format("{} x {} x {}", g->cells[0], g->cells[1], g->cells[2]), number(g->cell_to_particle),
          number(g->domain_to_cell)};
}

}  // namespace

std::optional<document::Table> under_way_table(const CampaignContext& c) {
  if (c.profile.under_way.empty()) return std::nullopt;
  document::Table t{{"run", "cells", "S_c/d_p", "S_d/S_c", "statistics", "mean p(45 mm), Pa", "SD p(45 mm), Pa",
                     "dominant frequency, Hz"},
                    {},
                    {}};
  for (const auto& u : c.profile.under_way) {
    auto row = grid_cells(u.parameters);
    row.insert(row.begin(), "`" + u.id + "`");
    try {
      const auto r = results::readings_of(u);
      row.push_back(fmt::format("{}-{} s", number(r.window[0]), number(r.window[1])));
      row.push_back(with_interval(r.pressure_45mm_mean, r.pressure_45mm_mean_half_width));
      row.push_back(with_interval(r.pressure_45mm_sd, r.pressure_45mm_sd_half_width));
      row.push_back(with_interval(r.pressure_frequency, r.pressure_frequency_half_width));
    } catch (const core::InputError& e) {
      row.push_back(std::string("could not be read: ") + e.what());
      row.resize(t.header.size(), "-");
    }
    t.rows.push_back(std::move(row));
  }
  t.caption = "Runs under way: planned runs that had not finished when their results were kept, each over its statistics "
              "window up to the end at which its targets were last read (95 % intervals, as for the finished runs). They "
              "are still pending: no verdict, bracket or threshold of this report reads them.";
  return t;
}

}  // namespace cfddem::findings
