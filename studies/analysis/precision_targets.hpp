#pragma once
// How precisely a run must know its figures before it may stop (an adaptive profile's "until"):
//   {"pressure_z45mm.sd": 0.075, "pressure_z5mm.mean": 0.02, "pressure_z45mm.frequency": 0.15,
//    "pressure_point0.q995": 0.10}
// Each key is COLUMN.STATISTIC of the run's series.csv, each value the largest relative half-width
// of its 95 % interval (half-width / |value|) the run accepts. Statistics (series_analysis.hpp):
// mean and sd (intervals from the integrated autocorrelation time), frequency (the spread of the
// peak over non-overlapping segments), q995 (the 99.5 % quantile's block-bootstrap interval, whose
// half-width is taken as (upper - lower) / 2).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/analysis/series_analysis.hpp"

namespace cfddem::analysis {

enum class TargetStatistic { mean, sd, frequency, q995 };

struct PrecisionTarget {
  std::string key;     // as written: "pressure_z45mm.sd"
  std::string column;  // "pressure_z45mm"
  TargetStatistic statistic;
  double relative_half_width;  // accepted, in (0, 1]
};

// Throws core::InputError(field.KEY, ...) for a key that is not COLUMN.STATISTIC, an unknown
// statistic or a value outside (0, 1]; `until` must be a non-empty object.
std::vector<PrecisionTarget> parse_precision_targets(const nlohmann::json& until, const std::string& field);

// The fewest segments a frequency target is met with. A run stops at the first reading precise
// enough, and a reading from few segments is lucky often: the spread of four peaks has three degrees
// of freedom. Stopping at the first reading of 10 % left 95 % intervals that covered 74-84 % of
// synthetic bubbling signals (lines 0.15-0.8 Hz wide at 2.2 and 3.1 Hz, read each second from 3 s
// to 30 s); with eight segments at least they cover 91-96 % (precision_targets_test.cpp).
inline constexpr double kFewestSegmentsToStop = 8;

// Whether a reading of `target` from `effective_samples` samples (segments for a frequency) may stop
// a run: false only for a frequency from fewer than kFewestSegmentsToStop segments.
bool enough_to_stop(const PrecisionTarget& target, double effective_samples);

struct TargetReading {
  PrecisionTarget target;
  bool available = false;  // the series holds the column and the statistic could be estimated
  double value = 0, half_width = 0, relative = 0;
  // The interval's effectively independent samples (segments for the frequency), whose Student t
  // quantile it pays; 0 where it pays none (the quantile's bootstrap).
  double effective_samples = 0;
  bool met = false;
};

// The targets read from an analysis of the run's series over its window; a target whose column the
// analysis lacks, or whose statistic it could not estimate (a constant column's frequency), is not
// met, nor a frequency read from fewer than kFewestSegmentsToStop segments.
std::vector<TargetReading> read_targets(const SeriesAnalysis& analysis, const std::vector<PrecisionTarget>& targets);

bool all_met(const std::vector<TargetReading>& readings);

// The window length a target needs by the square-root rule: each statistic here is estimated from
// a number n of effectively independent samples, segments or blocks that grows with the window, so
// its 95 % half-width t(n - 1) SE falls as t(n - 1) / sqrt(n): a reading of relative half-width r
// over a window of length w needs the w' with r (t(n' - 1) / t(n - 1)) sqrt(n / n') = accepted,
// n' = n w' / w; without t (effective_samples 0) w' = w (r / accepted)^2. The t factor matters
// for the frequency, whose few segments pay t(4) = 2.78 at five. A frequency also needs the window
// that holds kFewestSegmentsToStop segments, w' >= w x 8 / n (segments grow with the window). A met
// target needs the window it has; one the analysis could not estimate, infinity. A projection from
// one reading, whose own half-width is uncertain: for planning, not for stopping.
double window_needed(const TargetReading& reading, double window);
// The square-root rule alone, without the segments' floor: the window at which the reading's
// half-width would reach its target (`window` where it already has; infinity unestimated).
double window_for_width(const TargetReading& reading, double window);

nlohmann::json to_json(const std::vector<TargetReading>& readings);

}  // namespace cfddem::analysis
