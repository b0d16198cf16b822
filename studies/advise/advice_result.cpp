#include "studies/advise/advice_result.hpp"

namespace cfddem::advise {

AdviceResult compute_advice(const AdviceRequest& r, const refmap::Thresholds& t, const std::string& source) {
  AdviceResult out{r, t, source, refmap::advise_domain(r.domain, r.particle_diameter, r.dims, t), {}, {}, {}, {}};
  out.grids = refmap::suggest_grids(r.domain, r.particle_diameter, r.dims, kSuggestedGrids, t);
  if (r.dims == refmap::Dims::three_d) {
    const auto pseudo = refmap::advise_domain(r.domain, r.particle_diameter, refmap::Dims::two_d, t);
    // One cell in depth only makes sense for a bed no deeper than its largest admissible in-plane cell.
    if (pseudo.admissible && r.domain[1] <= pseudo.cell_size_max.value) {
      out.pseudo_2d = pseudo;
      out.pseudo_2d_grids = refmap::suggest_grids(r.domain, r.particle_diameter, refmap::Dims::two_d, kSuggestedGrids, t);
    }
  }
  if (r.cell) out.mesh = refmap::classify_mesh(r.domain, *r.cell, r.particle_diameter, r.dims, t);
  return out;
}

}  // namespace cfddem::advise
