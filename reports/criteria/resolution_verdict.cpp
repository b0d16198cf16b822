#include "reports/criteria/resolution_verdict.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace cfddem::criteria {

Reference finest_reference(const std::vector<const results::RunMetrics*>& runs) {
  const auto* fine =
      *std::max_element(runs.begin(), runs.end(), [](auto* a, auto* b) { return a->domain_to_cell < b->domain_to_cell; });
  return {fmt::format("the finest grid (S_d/S_c {:.3g})", fine->domain_to_cell), fine->pressure_45mm_sd,
          fine->frequency_centre(), fine->pressure_45mm_sd_half_width, fine->pressure_frequency_half_width, fine};
}

Reference coarsest_reference(const std::vector<const results::RunMetrics*>& runs) {
  const auto* coarse = *std::max_element(runs.begin(), runs.end(),
                                         [](auto* a, auto* b) { return a->cell_to_particle < b->cell_to_particle; });
  return {fmt::format("the coarsest grid (S_c/d_p {:.3g})", coarse->cell_to_particle), coarse->pressure_45mm_sd,
          coarse->frequency_centre(), coarse->pressure_45mm_sd_half_width, coarse->pressure_frequency_half_width,
          coarse};
}

Reference experiment_reference(const results::ExperimentalPressure& e) {
  return {"the experiment", e.sd_estimate.value, e.frequency_estimate.value, e.sd_estimate.half_width(),
          e.frequency_estimate.half_width(), nullptr};
}

Reference judging_reference(bool by_domain, const std::vector<const results::RunMetrics*>& runs) {
  return by_domain ? finest_reference(runs) : coarsest_reference(runs);
}

analysis::Verdict matches(const results::RunMetrics& r, const Reference& ref) {
  if (&r == ref.run) return analysis::Verdict::pass;
  const auto sd = analysis::equivalence_verdict(
      analysis::ratio_interval(r.pressure_45mm_sd, r.pressure_45mm_sd_half_width, ref.sd, ref.sd_half_width),
      {1.0 - kSdTolerance, 1.0 + kSdTolerance});
  const double f = r.frequency_centre();
  if (std::isnan(f) || std::isnan(ref.frequency)) return sd;
  const double tolerance = std::max(kFrequencyTolerance * ref.frequency, r.pressure_frequency.resolution);
  const double a = std::isfinite(r.pressure_frequency_half_width) ? r.pressure_frequency_half_width : 0.0;
  const double b = std::isfinite(ref.frequency_half_width) ? ref.frequency_half_width : 0.0;
  const double half = std::hypot(a, b), difference = f - ref.frequency;
  return analysis::both(sd, analysis::equivalence_verdict({difference - half, difference + half}, {-tolerance, tolerance}));
}

std::optional<std::string> reference_not_finished(const results::ProfileResults& profile, bool by_domain) {
  const results::RunResult* reference = nullptr;
  double extreme = 0;
  for (const auto& r : profile.runs) {
    const auto grid = results::planned_grid(r.parameters);
    if (!grid) continue;
    if (const double v = by_domain ? grid->domain_to_cell : grid->cell_to_particle; v > extreme) extreme = v, reference = &r;
  }
  if (!reference || reference->state == "done") return std::nullopt;
  return fmt::format("the sweep's reference grid ({} {:.3g}, `{}`) has not finished, and no other grid stands in for it",
                     by_domain ? "S_d/S_c" : "S_c/d_p", extreme, reference->id);
}

std::string resolution_rule(const Reference& ref) {
  return fmt::format("matches {} when SD of p 45 mm is within {:g} % and its dominant frequency (where the window "
                     "resolves one) within {:g} % or one spectral bin, judged on their 95 % intervals (pass inside, fail "
                     "outside, undecided across the edge)",
                     ref.name, 100 * kSdTolerance, 100 * kFrequencyTolerance);
}

}  // namespace cfddem::criteria
