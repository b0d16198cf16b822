#pragma once
// What a run under way had reached (campaign_results.hpp UnderWayRun): p(45 mm)'s mean, SD and
// dominant frequency over its statistics window up to its kept end, with the 95 % half-widths that a
// finished run's metrics get (run_metrics.hpp), so that the two read alike. The window's end is not
// chosen by the data (the run was still going on), so the intervals keep their fixed-length meaning.
#include <array>
#include <limits>

#include "reports/results/campaign_results.hpp"

namespace cfddem::results {

struct UnderWayReadings {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 2> window{0, 0};  // s: the scene's statistics start to the kept end
  double pressure_45mm_mean = kNaN, pressure_45mm_mean_half_width = kNaN;
  double pressure_45mm_sd = kNaN, pressure_45mm_sd_half_width = kNaN;
  double pressure_frequency = kNaN, pressure_frequency_half_width = kNaN;  // Hz
};

// Throws core::InputError naming the file when the run's scene lacks its statistics window or its
// series lacks p(45 mm). Figures stay NaN where the window is too short for them.
UnderWayReadings readings_of(const UnderWayRun& run);

}  // namespace cfddem::results
