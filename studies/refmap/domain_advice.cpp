#include "studies/refmap/domain_advice.hpp"

#include <fmt/format.h>

namespace cfddem::refmap {

namespace {

constexpr double kMm = 1e3;

std::vector<Shortfall> shortfalls_of_empty_interval(const DomainAdvice& a, const Thresholds& t) {
  const double x_lo = t.lower.value;
  const double y_dr = t.domain_resolution.value;
  const double y_best = a.alpha / x_lo;  // at the smallest allowed cell
  const double x_best = a.alpha / y_dr;  // at the largest resolving cell
  std::vector<Shortfall> out;
  out.push_back({"domain_resolution", "S_d/S_c", y_best, y_dr, y_best / y_dr - 1.0,
                 fmt::format("at the smallest allowed cell S_c = {:.4g} d_p = {:.3f} mm, S_d/S_c is only {:.2f} "
                             "(needs {:.4g}): relax the domain resolution criterion by {:.1f} %",
                             x_lo, a.cell_size_min.value * kMm, y_best, y_dr, (1.0 - y_best / y_dr) * 100.0)});
  out.push_back({"lower_limit", "S_c/d_p", x_best, x_lo, x_best / x_lo - 1.0,
                 fmt::format("at the largest resolving cell S_c = S_d/{} = {:.3f} mm, S_c/d_p is only {:.2f} "
                             "(needs {:.4g}): relax the lower limit by {:.1f} %",
                             y_dr, a.cell_size_max.value * kMm, x_best, x_lo, (1.0 - x_best / x_lo) * 100.0)});
  out.push_back({"alpha", "S_d/d_p", a.alpha, a.alpha_min, a.alpha / a.alpha_min - 1.0,
                 fmt::format("or change the problem: S_d/d_p = {:.2f} must reach {:.2f}, i.e. d_p <= {:.4g} mm "
                             "or S_d >= {:.4g} mm",
                             a.alpha, a.alpha_min, a.domain_size / a.alpha_min * kMm,
                             a.alpha_min * a.particle_diameter * kMm)});
  return out;
}

Shortfall pcm_shortfall(const DomainAdvice& a, const Thresholds& t) {
  const double y_at_pcm = a.alpha / t.pcm.value;
  return {"pcm", "S_d/S_c", y_at_pcm, t.domain_resolution.value, y_at_pcm / t.domain_resolution.value - 1.0,
          fmt::format("PCM needs S_c >= {:.4g} d_p = {:.3f} mm, where S_d/S_c would be {:.2f} < {:.4g}; PCM needs "
                      "S_d/d_p >= {:.2f} (here {:.2f}): use the exact (analytical) void fraction",
                      t.pcm.value, a.pcm_cell_size_min.value * kMm, y_at_pcm, t.domain_resolution.value,
                      a.alpha_min_pcm, a.alpha)};
}

}  // namespace

DomainAdvice advise_domain(const core::Length3& domain, double d_p, Dims dims, const Thresholds& t) {
  DomainAdvice a{};
  a.dims = dims;
  a.domain = domain;
  a.particle_diameter = d_p;
  a.domain_size = effective_size(domain, dims);
  a.alpha = a.domain_size / d_p;
  const auto& dr = t.domain_resolution;
  a.cell_size_min = {t.lower.value * d_p, t.lower.low() * d_p, t.lower.high() * d_p};
  a.cell_size_max = {a.domain_size / dr.value, a.domain_size / dr.high(), a.domain_size / dr.low()};
  a.pcm_cell_size_min = {t.pcm.value * d_p, t.pcm.low() * d_p, t.pcm.high() * d_p};
  a.alpha_min = t.alpha_min();
  a.alpha_min_pcm = t.alpha_min_pcm();
  a.admissible = a.cell_size_min.value <= a.cell_size_max.value;
  a.admissible_within_band = a.cell_size_min.band_low <= a.cell_size_max.band_high;
  a.pcm_admissible = a.pcm_cell_size_min.value <= a.cell_size_max.value;
  a.pcm_admissible_within_band = a.pcm_cell_size_min.band_low <= a.cell_size_max.band_high;
  if (!a.admissible) {
    a.shortfalls = shortfalls_of_empty_interval(a, t);
  } else if (!a.pcm_admissible) {
    a.shortfalls.push_back(pcm_shortfall(a, t));
  }
  return a;
}

}  // namespace cfddem::refmap
