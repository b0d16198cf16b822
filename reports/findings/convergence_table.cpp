#include "reports/findings/convergence_table.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include <fmt/format.h>

#include "reports/findings/figure_data.hpp"
#include "studies/analysis/grid_convergence.hpp"

namespace cfddem::findings {

std::vector<const results::RunMetrics*> distinct_grids(std::vector<const results::RunMetrics*> runs) {
  std::sort(runs.begin(), runs.end(), [](auto* a, auto* b) { return a->cell_to_particle < b->cell_to_particle; });
  std::vector<const results::RunMetrics*> grids;
  for (const auto* r : runs)
    if (grids.empty() || r->cell_to_particle > grids.back()->cell_to_particle * (1 + 1e-9)) grids.push_back(r);
  return grids;
}

std::optional<document::Table> grid_convergence_table(const std::vector<const results::RunMetrics*>& runs) {
  auto grids = distinct_grids(runs);
  if (grids.size() < 3) return std::nullopt;
  grids.resize(3);
  using Of = std::function<double(const results::RunMetrics&)>;
  const struct {
    const char* name;
    Of value, half_width;
  } quantities[] = {
      {"mean p 5 mm [Pa]", [](const auto& r) { return r.pressure_5mm_mean; },
       [](const auto& r) { return r.pressure_5mm_mean_half_width; }},
      {"mean p 45 mm [Pa]", [](const auto& r) { return r.pressure_45mm_mean; },
       [](const auto& r) { return r.pressure_45mm_mean_half_width; }},
      {"SD p 45 mm [Pa]", [](const auto& r) { return r.pressure_45mm_sd; },
       [](const auto& r) { return r.pressure_45mm_sd_half_width; }},
      {"f p 45 mm [Hz]", [](const auto& r) { return r.frequency_centre(); },
       [](const auto& r) { return r.pressure_frequency_half_width; }}};
  document::Table t{{"quantity", "finest", "middle", "coarsest", "convergence", "order p", "extrapolated", "GCI fine"},
                    {},
                    fmt::format("Grid convergence index (Celik et al. 2008, J. Fluids Eng. 130, 078001) over the three "
                                "finest grids, S_c/d_p {}, {}, {} (r21 = {}, r32 = {}). The statistics carry their own "
                                "sampling noise: where a difference between two grids lies within its 95 % interval "
                                "the sequence is 'within noise' and no order is observed.",
                                number(grids[0]->cell_to_particle), number(grids[1]->cell_to_particle),
                                number(grids[2]->cell_to_particle),
                                number(grids[1]->cell_to_particle / grids[0]->cell_to_particle),
                                number(grids[2]->cell_to_particle / grids[1]->cell_to_particle))};
  for (const auto& q : quantities) {
    const double f1 = q.value(*grids[0]), f2 = q.value(*grids[1]), f3 = q.value(*grids[2]);
    if (!(std::isfinite(f1) && std::isfinite(f2) && std::isfinite(f3))) {
      t.rows.push_back({q.name, number(f1), number(f2), number(f3), "n/a", "", "", "not on all three grids"});
      continue;
    }
    const auto at = [&](int i, double f) {
      return analysis::GridValue{grids[i]->cell_to_particle, f, q.half_width(*grids[i])};
    };
    const auto g = analysis::grid_convergence(at(0, f1), at(1, f2), at(2, f3));
    t.rows.push_back({q.name, number(f1), number(f2), number(f3), analysis::to_string(g.kind), number(g.order),
                      number(g.extrapolated), std::isfinite(g.gci_fine) ? percent(g.gci_fine) : "n/a"});
  }
  return t;
}

}  // namespace cfddem::findings
