#include "studies/advise/figures.hpp"

#include <fmt/format.h>

#include "studies/plot/figure_number.hpp"

namespace cfddem::advise {

namespace {

DomainCurve curve(const refmap::DomainAdvice& a, const std::vector<refmap::GridSuggestion>& grids,
                  const std::string& what, const std::string& grids_legend) {
  DomainCurve c{a.alpha, fmt::format("{}: alpha = {}", what, plot::figure_number(a.alpha)), {}, grids_legend};
  for (const auto& g : grids) {
    c.grids.push_back({g.verdict.point, fmt::format("{}x{}x{}", g.cells[0], g.cells[1], g.cells[2])});
  }
  return c;
}

}  // namespace

MapFigure advice_figure(const AdviceResult& r) {
  MapFigure f;
  f.thresholds = r.thresholds;
  const auto& q = r.request;
  f.title = fmt::format("Reference map (Peng et al. 2014, Fig. 11): domain {:.4g} x {:.4g} x {:.4g} mm, d_p {:.4g} mm",
                        q.domain[0] * 1e3, q.domain[1] * 1e3, q.domain[2] * 1e3, q.particle_diameter * 1e3);
  const bool three_d = r.domain.dims == refmap::Dims::three_d;
  f.domains.push_back(curve(r.domain, r.grids, three_d ? "your domain, 3-D" : "your domain, 2-D",
                            three_d ? "suggested 3-D grids" : "suggested 2-D grids"));
  if (r.pseudo_2d)
    f.domains.push_back(curve(*r.pseudo_2d, r.pseudo_2d_grids, "pseudo-2-D variant", "suggested pseudo-2-D grids"));
  if (r.mesh) {
    std::string label = "mesh";
    if (q.cell_counts) label = fmt::format("{}x{}x{}", (*q.cell_counts)[0], (*q.cell_counts)[1], (*q.cell_counts)[2]);
    f.mesh = LabelledPoint{r.mesh->verdict.point, label};
  }
  return f;
}

MapFigure literature_figure(const refmap::LiteratureCheck& check, const refmap::Thresholds& thresholds) {
  MapFigure f;
  f.thresholds = thresholds;
  f.literature = &check;
  f.title = fmt::format(
      "Literature on the reference map (Peng et al. 2014, Fig. 12): {} cases, {} ({:.1f} %) ideal at two decimals",
      check.cases.size(), check.inside_seed_precision, check.percent(check.inside_seed_precision));
  return f;
}

}  // namespace cfddem::advise
