#pragma once
// Seed Fig. 4 (pcm_critical) and Fig. 5 (flow_regimes): is PCM acceptable on a grid? chi =
// p_max,PCM / p_max,exact of the local pressure 45 mm up; psi_m,max the largest normalised net mass
// flow rate (seed Eq. 15) over the window. One rule for the report and for a sweep that refines itself.
#include <array>
#include <string>
#include <vector>

#include "reports/results/run_metrics.hpp"
#include "studies/analysis/equivalence.hpp"

namespace cfddem::criteria {

// A PCM run is acceptable when its psi_m,max is at most kPsiAcceptable and chi (when an
// exact run on the same grid exists) is within kChiTolerance of 1: the seed finds psi_m,max
// above 8.95 % below the critical ratio and below 0.001 % above it, and chi around 1.0. chi is judged
// by the interval of the 99.5 % quantiles' ratio where the runs have one (pass inside the band, fail
// outside, undecided across an edge), as the seed's chi of maxima grows with the window.
inline constexpr double kPsiAcceptable = 0.01;
inline constexpr double kChiTolerance = 0.25;

struct PcmPoint {
  double cell_to_particle;
  std::array<int, 3> cells;
  double inlet_velocity;
  double chi;             // NaN without an exact partner
  // chi of the 99.5 % quantiles instead of the maxima, and the interval the two quantiles' intervals
  // bound it to (lower PCM over upper exact, upper over lower); NaN where a quantile is missing.
  double chi_quantile, chi_quantile_lower, chi_quantile_upper;
  double psi_pcm, psi_exact;
  double peak_pcm, peak_exact;  // Pa
  // psi_m,max at most kPsiAcceptable (a maximum: no interval) and chi within kChiTolerance of 1, judged
  // on the 99.5 % quantiles' chi interval where there is one (studies/analysis/equivalence.hpp), on the
  // seed's chi of maxima otherwise.
  analysis::Verdict verdict;
  bool acceptable;  // verdict == pass
};

// PCM runs paired with the exact run of the same grid and velocity, by velocity, then S_c/d_p.
std::vector<PcmPoint> pcm_points(const std::vector<results::RunMetrics>& runs);

// The rule in words; where none of `points` has an exact partner (a campaign of PCM runs only, such as
// flow_regimes), the rule it was judged by: psi_m,max alone.
std::string pcm_rule();
std::string pcm_rule(const std::vector<PcmPoint>& points);

}  // namespace cfddem::criteria
