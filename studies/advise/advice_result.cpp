#include "studies/advise/advice_result.hpp"

#include <fmt/format.h>

namespace cfddem::advise {

namespace {

constexpr double kMm = 1e3;

std::string pseudo_2d_refusal(const AdviceRequest& r, const refmap::DomainAdvice& pseudo) {
  if (!pseudo.admissible) {
    return fmt::format("with area-based sizes no cell is admissible either (S_d/d_p = {:.4g} < {:.4g})", pseudo.alpha,
                       pseudo.alpha_min);
  }
  // --dims 2d rates a one-cell-deep mesh by its in-plane cell alone; it is still listed there.
  return fmt::format(
      "a cell spanning the {:.4g} mm depth ({:.3g} d_p) would be deeper than the largest admissible cell in the plane "
      "({:.4g} mm = S_d/{:.3g} with area-based sizes), so longer in depth than across. `--dims 2d` rates one-cell-deep "
      "grids of this domain anyway, for a model that is pseudo-2-D by design",
      r.domain[1] * kMm, r.domain[1] / r.particle_diameter, pseudo.cell_size_max.value * kMm,
      pseudo.domain_size / pseudo.cell_size_max.value);
}

}  // namespace

AdviceResult compute_advice(const AdviceRequest& r, const refmap::Thresholds& t, const std::string& source) {
  AdviceResult out{r, t, source, refmap::advise_domain(r.domain, r.particle_diameter, r.dims, t), {}, {}, {}, {}, {}};
  out.grids = refmap::suggest_grids(r.domain, r.particle_diameter, r.dims, kSuggestedGrids, t);
  if (r.dims == refmap::Dims::three_d) {
    const auto pseudo = refmap::advise_domain(r.domain, r.particle_diameter, refmap::Dims::two_d, t);
    // One cell in depth only makes sense for a bed no deeper than its largest admissible in-plane cell.
    if (pseudo.admissible && r.domain[1] <= pseudo.cell_size_max.value) {
      out.pseudo_2d = pseudo;
      out.pseudo_2d_grids = refmap::suggest_grids(r.domain, r.particle_diameter, refmap::Dims::two_d, kSuggestedGrids, t);
    } else {
      out.pseudo_2d_refusal = pseudo_2d_refusal(r, pseudo);
    }
  }
  if (r.cell) out.mesh = refmap::classify_mesh(r.domain, *r.cell, r.particle_diameter, r.dims, t);
  return out;
}

}  // namespace cfddem::advise
