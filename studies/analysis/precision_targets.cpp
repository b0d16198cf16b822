#include "studies/analysis/precision_targets.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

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

// value, half-width, or nothing when the analysis could not estimate the statistic.
std::optional<std::pair<double, double>> estimate_of(const ColumnStatistics& c, TargetStatistic s) {
  switch (s) {
    case TargetStatistic::mean: return std::pair{c.mean.value, c.mean.half_width()};
    case TargetStatistic::sd: return std::pair{c.standard_deviation.value, c.standard_deviation.half_width()};
    case TargetStatistic::frequency:
      if (!c.frequency) return std::nullopt;
      return std::pair{c.frequency->frequency.value, c.frequency->frequency.half_width()};
    case TargetStatistic::q995:
      if (!c.high_quantile) return std::nullopt;
      return std::pair{c.high_quantile->value, 0.5 * (c.high_quantile->upper - c.high_quantile->lower)};
  }
  return std::nullopt;
}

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
      if (const auto e = estimate_of(*column, t.statistic); e && std::isfinite(e->first) && std::isfinite(e->second)) {
        r.available = true;
        r.value = e->first;
        r.half_width = e->second;
        r.relative = e->first != 0.0 ? e->second / std::abs(e->first) : INFINITY;
        r.met = r.relative <= t.relative_half_width;
      }
    }
    out.push_back(r);
  }
  return out;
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
    } else {
      row["value"] = nullptr;
    }
    out.push_back(row);
  }
  return out;
}

double window_needed(const TargetReading& reading, double window) {
  if (!reading.available || !std::isfinite(reading.relative)) return INFINITY;
  if (reading.met) return window;
  const double ratio = reading.relative / reading.target.relative_half_width;
  return window * ratio * ratio;
}

}  // namespace cfddem::analysis
