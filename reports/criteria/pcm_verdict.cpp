#include "reports/criteria/pcm_verdict.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "studies/analysis/critical_ratio.hpp"

namespace cfddem::criteria {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

analysis::Verdict verdict_of(const PcmPoint& p) {
  const auto psi = p.psi_pcm <= kPsiAcceptable ? analysis::Verdict::pass : analysis::Verdict::fail;
  const analysis::Interval band{1.0 - kChiTolerance, 1.0 + kChiTolerance};
  const auto chi = std::isfinite(p.chi_quantile_lower) && std::isfinite(p.chi_quantile_upper)
                       ? analysis::equivalence_verdict({p.chi_quantile_lower, p.chi_quantile_upper}, band)
                   : std::isnan(p.chi) ? analysis::Verdict::pass  // judged on psi_m alone
                                       : analysis::equivalence_verdict({p.chi, p.chi}, band);
  return analysis::both(psi, chi);
}

}  // namespace

std::string pcm_rule() {
  return fmt::format("PCM acceptable when psi_m,max <= {:g} % and |chi - 1| <= {:g}, chi judged on the interval of the "
                     "99.5 % quantiles' ratio where there is one (pass inside, fail outside, undecided across the edge)",
                     100 * kPsiAcceptable, kChiTolerance);
}

std::string pcm_rule(const std::vector<PcmPoint>& points) {
  const bool paired = std::any_of(points.begin(), points.end(), [](const PcmPoint& p) { return !std::isnan(p.chi); });
  if (paired || points.empty()) return pcm_rule();
  return fmt::format("PCM acceptable when psi_m,max <= {:g} %; judged on psi_m,max alone, as no PCM run here has an "
                     "exact-method run on its grid and velocity to give chi",
                     100 * kPsiAcceptable);
}

std::vector<PcmPoint> pcm_points(const std::vector<results::RunMetrics>& runs) {
  std::vector<PcmPoint> out;
  for (const auto& pcm : runs) {
    if (pcm.method != "pcm") continue;
    const auto exact = std::find_if(runs.begin(), runs.end(), [&](const results::RunMetrics& r) {
      return r.method == "exact" && r.cells == pcm.cells && r.inlet_velocity == pcm.inlet_velocity;
    });
    PcmPoint p{pcm.cell_to_particle, pcm.cells, pcm.inlet_velocity, kNaN, kNaN, kNaN, kNaN, pcm.psi_m_max, kNaN,
               pcm.local_pressure_max, kNaN, analysis::Verdict::undecided, false};
    if (exact != runs.end()) {
      p.peak_exact = exact->local_pressure_max;
      p.psi_exact = exact->psi_m_max;
      if (p.peak_exact > 0) p.chi = analysis::chi(p.peak_pcm, p.peak_exact);
      if (exact->local_pressure_quantile_lower > 0) {
        p.chi_quantile = pcm.local_pressure_quantile / exact->local_pressure_quantile;
        p.chi_quantile_lower = pcm.local_pressure_quantile_lower / exact->local_pressure_quantile_upper;
        p.chi_quantile_upper = pcm.local_pressure_quantile_upper / exact->local_pressure_quantile_lower;
      }
    }
    p.verdict = verdict_of(p);
    p.acceptable = p.verdict == analysis::Verdict::pass;
    out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const PcmPoint& a, const PcmPoint& b) {
    return a.inlet_velocity != b.inlet_velocity ? a.inlet_velocity < b.inlet_velocity : a.cell_to_particle < b.cell_to_particle;
  });
  return out;
}

}  // namespace cfddem::criteria
