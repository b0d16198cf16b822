#pragma once
// The second published bed (campaign 8, study "published_profiles"): a run's time-averaged particle
// speed across the width at the measured heights against Yue et al. (2020)'s PIV profiles
// (reports/results/published_profiles.hpp): the RMS and mean difference at the measured points,
// the spout's peak speed and its width at half the peak, and a figure per height.
#include "reports/findings/campaign_findings.hpp"
#include "reports/results/published_profiles.hpp"

namespace cfddem::findings {

// Linear interpolation of the profile's speed (or of `values`, one per point) at x; NaN outside its
// points.
double profile_at(const results::SpeedProfile& p, double x);
double profile_at(const results::SpeedProfile& p, const std::vector<double>& values, double x);

// The width of the peak at half its height: from the largest speed, outwards on either side to
// where the profile first falls below half of it (linearly interpolated); NaN if it never does.
double half_peak_width(const results::SpeedProfile& p);

struct ProfileComparison {
  int points = 0;                      // measured points inside the model's range
  double rms_difference = 0;           // m/s, model - measured at those points
  double mean_difference = 0;          // m/s
  double measured_peak = 0, model_peak = 0;    // m/s
  double measured_width = 0, model_width = 0;  // m, half_peak_width
  // From the model's 95 % intervals (NaN and -1 when it has none): the half-width at its peak, and
  // the measured points that lie outside the model's interval there (interpolated like the speed).
  double model_peak_half_width = 0;
  int points_outside_interval = -1;
};
ProfileComparison compare_profiles(const results::SpeedProfile& model, const results::SpeedProfile& measured);

CampaignFindings published_profile_findings(const CampaignContext& context);

}  // namespace cfddem::findings
