#include "reports/findings/literature_findings.hpp"

#include <map>

#include <fmt/format.h>

#include "literature/table4_loader.hpp"
#include "reports/findings/advice_table.hpp"
#include "studies/advise/figures.hpp"
#include "studies/plot/figure_number.hpp"
#include "studies/plot/gnuplot.hpp"
#include "studies/refmap/literature_check.hpp"

namespace cfddem::findings {

namespace {

// The distinct grids run, one point each, on the curve of their domain's alpha.
std::vector<advise::DomainCurve> run_curves(const std::vector<results::RunMetrics>& runs) {
  std::map<std::array<int, 3>, const results::RunMetrics*> grids;
  for (const auto& r : runs) grids.emplace(r.cells, &r);
  std::map<long, advise::DomainCurve> by_alpha;
  for (const auto& [cells, r] : grids) {
    const double alpha = r->cell_to_particle * r->domain_to_cell;
    auto& curve = by_alpha[std::lround(alpha * 10)];
    curve.alpha = alpha;
    curve.label = fmt::format("alpha = {} (the campaign's domain)", plot::figure_number(alpha));
    curve.grids_legend = "campaign grids";
    curve.grids.push_back({{r->cell_to_particle, r->domain_to_cell}, fmt::format("{}x{}x{}", cells[0], cells[1], cells[2])});
  }
  std::vector<advise::DomainCurve> out;
  for (auto& [key, curve] : by_alpha) out.push_back(std::move(curve));
  return out;
}

}  // namespace

document::Section literature_section(const std::vector<results::RunMetrics>& runs, const refmap::Thresholds& measured,
                                     const std::filesystem::path& figure_folder) {
  const auto table = literature::load_table4(literature::embedded_table4(), literature::kEmbeddedTable4Name);
  document::Section s{"The reference map, the literature and the campaign grids", {}};
  if (auto advice = advice_table(runs, measured)) s.table(std::move(*advice));
  for (const auto& [name, thresholds] : {std::pair{"seed", refmap::kSeedThresholds}, std::pair{"measured", measured}}) {
    const auto check = refmap::check_literature(table.cases, thresholds);
    auto figure = advise::literature_figure(check, thresholds);
    figure.domains = run_curves(runs);
    figure.title = fmt::format("{} criteria: {} of {} literature cases ({:.1f} %) ideal at two decimals", name,
                               check.inside_seed_precision, check.cases.size(), check.percent(check.inside_seed_precision));
    const auto png = figure_folder / fmt::format("literature_map_{}.png", name);
    plot::render_png(advise::map_script(figure), png);
    s.figure(png, fmt::format("Seed Fig. 12 analog with the {} criteria; the grids the campaigns ran on the reference "
                              "bed's curve.", name));
  }
  return s;
}

}  // namespace cfddem::findings
