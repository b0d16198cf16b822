#include "reports/findings/advice_table.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "reports/findings/figure_data.hpp"
#include "studies/refmap/domain_advice.hpp"

namespace cfddem::findings {

namespace {

struct Bed {
  core::Length3 domain;
  double particle_diameter;
  bool one_cell_deep = false;  // some run meshed the depth with one cell: the pseudo-2-D reading applies
};

std::vector<Bed> beds_of(const std::vector<results::RunMetrics>& runs) {
  std::map<std::pair<core::Length3, double>, Bed> beds;
  for (const auto& r : runs) {
    if (!(r.particle_diameter > 0)) continue;
    auto& b = beds.try_emplace({r.domain, r.particle_diameter}, Bed{r.domain, r.particle_diameter}).first->second;
    b.one_cell_deep = b.one_cell_deep || std::count(r.cells.begin(), r.cells.end(), 1) > 0;
  }
  std::vector<Bed> out;
  for (auto& [key, bed] : beds) out.push_back(bed);
  return out;
}

std::string mm(double metres) { return fmt::format("{:.4g}", metres * 1e3); }

// "2.52 mm (1.63 d_p)": a cell size and the ratio it stands for.
std::string cell_size(double metres, double d_p) {
  return fmt::format("{} mm ({} d_p)", mm(metres), number(metres / d_p, 3));
}

std::vector<std::string> row(const Bed& bed, refmap::Dims dims, const char* criteria, const refmap::Thresholds& t) {
  const auto a = refmap::advise_domain(bed.domain, bed.particle_diameter, dims, t);
  const double d_p = bed.particle_diameter;
  const std::string pcm = a.pcm_admissible ? fmt::format("from {}", cell_size(a.pcm_cell_size_min.value, d_p))
                                           : fmt::format("nowhere (needs alpha {}, here {})",
                                                         number(a.alpha_min_pcm, 4), number(a.alpha, 4));
  return {fmt::format("{} x {} x {} mm, d_p {} mm", mm(bed.domain[0]), mm(bed.domain[1]), mm(bed.domain[2]), mm(d_p)),
          dims == refmap::Dims::two_d ? "area-based (pseudo-2-D)" : "volume-based (3-D)",
          criteria,
          number(a.alpha, 4),
          a.admissible ? cell_size(a.cell_size_min.value, d_p) : "none",
          cell_size(a.cell_size_max.value, d_p),
          a.admissible ? pcm : "no admissible cell"};
}

}  // namespace

std::optional<document::Table> advice_table(const std::vector<results::RunMetrics>& runs,
                                            const refmap::Thresholds& measured) {
  const auto beds = beds_of(runs);
  if (beds.empty()) return std::nullopt;
  document::Table t{{"bed", "sizes (seed Eq. 14)", "criteria", "alpha = S_d/d_p", "cell size from (lower limit)",
                     "to (domain resolution)", "PCM"},
                    {},
                    "What `cfddem-advise --domain --dp` advises for each bed the campaigns ran, under the seed's "
                    "criteria and under those measured here (the thresholds JSON beside this report; a criterion "
                    "not bracketed keeps the seed's value). The exact void fraction is admissible wherever a cell "
                    "is."};
  for (const auto& bed : beds) {
    std::vector<refmap::Dims> measures{refmap::Dims::three_d};
    if (bed.one_cell_deep) measures.push_back(refmap::Dims::two_d);
    for (const auto dims : measures) {
      t.rows.push_back(row(bed, dims, "seed", refmap::kSeedThresholds));
      t.rows.push_back(row(bed, dims, "measured", measured));
    }
  }
  return t;
}

}  // namespace cfddem::findings
