#include "studies/analysis/precision_targets.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "studies/signal/estimate.hpp"

namespace cfddem::analysis {

using core::InputError;
using nlohmann::json;

namespace {

constexpr std::pair<const char*, TargetStatistic> kStatistics[] = {{"mean", TargetStatistic::mean},
                                                                   {"sd", TargetStatistic::sd},
                                                                   {"frequency", TargetStatistic::frequency},
                                                                   {"q995", TargetStatistic::q995}};

TargetStatistic statistic_named(const std::string& name, const std::string& field, const std::string& key) {
  for (const auto& [n, s] : kStatistics)
    if (name == n) return s;
  throw InputError(field, key, "must be COLUMN.STATISTIC with STATISTIC one of mean, sd, frequency, q995");
}

struct Reading {
  double value, half_width, effective_samples;
};

// The statistic's estimate, or nothing when the analysis could not estimate it.
std::optional<Reading> estimate_of(const ColumnStatistics& c, TargetStatistic s) {
  const auto of = [](const signal::Estimate& e) { return Reading{e.value, e.half_width(), e.effective_samples}; };
  switch (s) {
    case TargetStatistic::mean: return of(c.mean);
    case TargetStatistic::sd: return of(c.standard_deviation);
    case TargetStatistic::frequency:
      if (!c.frequency) return std::nullopt;
      return of(c.frequency->frequency);
    case TargetStatistic::q995:
      if (!c.high_quantile) return std::nullopt;
      return Reading{c.high_quantile->value, 0.5 * (c.high_quantile->upper - c.high_quantile->lower), 0.0};
  }
  return std::nullopt;
}

// Student's t at 95 % for n effective samples: the half-width of a unit standard error.
double t95(double n) { return signal::Estimate{0.0, 1.0, n}.half_width(); }

}  // namespace

std::vector<PrecisionTarget> parse_precision_targets(const json& until, const std::string& field) {
  if (!until.is_object() || until.empty())
    throw InputError(field, until.dump(), "must be an object of COLUMN.STATISTIC: relative half-width, such as "
                                          "{\"pressure_z45mm.sd\": 0.075}");
  std::vector<PrecisionTarget> out;
  for (const auto& [key, value] : until.items()) {
    const auto dot = key.rfind('.');
    const std::string path = field + "." + key;
    if (dot == std::string::npos || dot == 0) throw InputError(path, key, "must be COLUMN.STATISTIC, such as pressure_z45mm.sd");
    const TargetStatistic s = statistic_named(key.substr(dot + 1), path, key);
    if (!value.is_number() || !(value.get<double>() > 0.0 && value.get<double>() <= 1.0))
      throw InputError(path, value.dump(), "must be a relative half-width in (0, 1], such as 0.075 for +-7.5 %");
    out.push_back({key, key.substr(0, dot), s, value.get<double>()});
  }
  return out;
}

std::vector<TargetReading> read_targets(const SeriesAnalysis& analysis, const std::vector<PrecisionTarget>& targets) {
  std::vector<TargetReading> out;
  for (const auto& t : targets) {
    TargetReading r{t};
    const auto column = std::find_if(analysis.columns.begin(), analysis.columns.end(),
                                     [&](const ColumnStatistics& c) { return c.name == t.column; });
    if (column != analysis.columns.end()) {
      if (const auto e = estimate_of(*column, t.statistic); e && std::isfinite(e->value) && std::isfinite(e->half_width)) {
        r.available = true;
        r.value = e->value;
        r.half_width = e->half_width;
        r.effective_samples = e->effective_samples;
        r.relative = e->value != 0.0 ? e->half_width / std::abs(e->value) : INFINITY;
        r.met = r.relative <= t.relative_half_width && enough_to_stop(t, r.effective_samples);
      }
    }
    out.push_back(r);
  }
  return out;
}

bool enough_to_stop(const PrecisionTarget& target, double effective_samples) {
  return target.statistic != TargetStatistic::frequency || effective_samples >= kFewestSegmentsToStop;
}

bool all_met(const std::vector<TargetReading>& readings) {
  return std::all_of(readings.begin(), readings.end(), [](const TargetReading& r) { return r.met; });
}

json to_json(const std::vector<TargetReading>& readings) {
  json out = json::array();
  for (const auto& r : readings) {
    json row{{"target", r.target.key}, {"accepted_relative_half_width", r.target.relative_half_width}, {"met", r.met}};
    if (r.available) {
      row["value"] = r.value;
      row["half_width"] = r.half_width;
      row["relative_half_width"] = r.relative;
      row["effective_samples"] = r.effective_samples;
    } else {
      row["value"] = nullptr;
    }
    out.push_back(row);
  }
  return out;
}

double window_for_width(const TargetReading& reading, double window) {
  if (!reading.available || !std::isfinite(reading.relative)) return INFINITY;
  if (reading.relative <= reading.target.relative_half_width) return window;
  const double ratio = reading.relative / reading.target.relative_half_width;
  const double plain = window * ratio * ratio;
  const double n = reading.effective_samples;
  if (!(n > 1.0)) return plain;
  // The relative half-width at w' falls with w' from r (at w) to below the target (at the plain
  // rule's w', where t is already smaller): bisect between them.
  const auto relative_at = [&](double w) { return reading.relative * t95(n * w / window) / t95(n) * std::sqrt(window / w); };
  double low = window, high = plain;
  for (int i = 0; i < 100 && high - low > 1e-12 * high; ++i) {
    const double mid = 0.5 * (low + high);
    (relative_at(mid) > reading.target.relative_half_width ? low : high) = mid;
  }
  return high;
}

double window_needed(const TargetReading& reading, double window) {
  if (!reading.available || !std::isfinite(reading.relative)) return INFINITY;
  if (reading.met) return window;
  double needed = window_for_width(reading, window);
  const double segments = reading.effective_samples;
  if (segments > 0 && !enough_to_stop(reading.target, segments))
    needed = std::max(needed, window * kFewestSegmentsToStop / segments);
  return needed;
}

}  // namespace cfddem::analysis
