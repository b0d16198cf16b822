#include "studies/analysis/series_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

#include "solver/core/csv.hpp"
#include "solver/core/input_error.hpp"
#include "studies/signal/time_series.hpp"

namespace cfddem::analysis {

using core::InputError;

namespace {
std::vector<std::string> header_of(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw InputError(csv.string(), "", "cannot be opened for reading");
  std::string line;
  if (!std::getline(in, line)) throw InputError(csv.string(), "", "is empty (needs a header line)");
  return core::split_csv_record(line, csv.string() + ":1");
}

signal::TimeSeries in_window(const signal::TimeSeries& s, double begin, double end) {
  signal::TimeSeries w = signal::window(s, begin, end);
  if (w.size() < 20)
    throw InputError("--window", fmt::format("{}:{}", begin, end), fmt::format("holds {} samples; needs at least 20", w.size()));
  return w;
}

ColumnStatistics statistics_of(const std::string& name, const signal::Truncation& start_up,
                               const signal::TimeSeries& w, double dt, std::size_t segments) {
  ColumnStatistics c;
  c.name = name;
  c.start_up = start_up;
  c.mean = signal::mean_with_uncertainty(w.values);
  c.standard_deviation = signal::standard_deviation_with_uncertainty(w.values);
  c.correlation_time = static_cast<double>(w.size()) / c.mean.effective_samples;
  const auto [lo, hi] = std::minmax_element(w.values.begin(), w.values.end());
  c.minimum = *lo;
  c.maximum = *hi;
  if (c.standard_deviation.value > 0) {
    // K chosen once here (analyze_series has refused K = 1), so that too short a window gets no
    // frequency rather than the estimate's exception.
    const std::size_t k = segments > 0 ? segments : signal::segments_for(w.values, 1 / dt);
    if (w.size() / k >= 8) c.frequency = signal::dominant_frequency_with_uncertainty(w.values, 1 / dt, k);
    c.high_quantile = signal::quantile_with_uncertainty(w.values, kHighQuantile, 0.95, 500);
  }
  return c;
}
}  // namespace

std::optional<std::pair<double, double>> parse_window(const std::string& text) {
  if (text == "auto") return std::nullopt;
  const auto colon = text.find(':');
  const auto number = [&](std::string_view s, double& v) {
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && p == s.data() + s.size() && std::isfinite(v);
  };
  double a = 0, b = 0;
  if (colon == std::string::npos || !number(std::string_view(text).substr(0, colon), a) ||
      !number(std::string_view(text).substr(colon + 1), b) || !(a < b))
    throw InputError("--window", text, "must be auto or A:B with times A < B in seconds");
  return std::make_pair(a, b);
}

SeriesAnalysis analyze_series(const std::filesystem::path& csv, const AnalyzeRequest& request) {
  if (request.frequency_segments == 1)
    throw InputError("--segments", "1", "must be 0 (as many as hold four dominant periods, at least 4) or at least 2");
  const std::vector<std::string> header = header_of(csv);
  if (std::find(header.begin(), header.end(), request.time_column) == header.end())
    throw InputError("--time-column", request.time_column, fmt::format("is not a column of {}", csv.string()));
  std::vector<std::string> names = request.columns;
  if (names.empty())
    for (const auto& h : header)
      if (h != request.time_column) names.push_back(h);
  for (const auto& n : names)
    if (std::find(header.begin(), header.end(), n) == header.end())
      throw InputError("--column", n, fmt::format("is not a column of {}", csv.string()));

  std::vector<signal::TimeSeries> series;
  for (const auto& n : names) series.push_back(signal::read_csv_columns(csv, request.time_column, n));
  SeriesAnalysis out;
  out.file = csv;
  out.time_column = request.time_column;
  out.level = request.level;
  out.resampled = !signal::is_uniform(series.front(), 1e-3);
  out.sample_interval = series.front().duration() / static_cast<double>(series.front().size() - 1);
  if (out.resampled)
    for (auto& s : series) s = signal::resample_uniform(s, out.sample_interval);
  std::vector<signal::Truncation> start_up;
  for (const auto& s : series) start_up.push_back(signal::mser5(s));
  out.end = series.front().time.back();
  if (request.window) {
    std::tie(out.begin, out.end) = *request.window;
  } else {
    out.window_found = true;
    out.begin = series.front().time.front();
    for (const auto& t : start_up) out.begin = std::max(out.begin, t.time);
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    const signal::TimeSeries w = in_window(series[i], out.begin, out.end);
    out.samples = w.size();
    out.columns.push_back(statistics_of(names[i], start_up[i], w, out.sample_interval, request.frequency_segments));
  }
  return out;
}

nlohmann::json to_json(const SeriesAnalysis& a) {
  const auto estimate = [&](const signal::Estimate& e) {
    return nlohmann::json{{"value", e.value}, {"standard_error", e.standard_error},
                          {"half_width", e.half_width(a.level)}, {"effective_samples", e.effective_samples}};
  };
  nlohmann::json columns = nlohmann::json::array();
  for (const auto& c : a.columns) {
    nlohmann::json j{{"name", c.name}, {"mean", estimate(c.mean)}, {"sd", estimate(c.standard_deviation)},
                     {"correlation_time_samples", c.correlation_time}, {"min", c.minimum}, {"max", c.maximum},
                     {"start_up", {{"end_time", c.start_up.time}, {"samples", c.start_up.samples},
                                   {"stationary", c.start_up.stationary}}}};
    j["quantile_99_5"] = nullptr;
    if (c.high_quantile)
      j["quantile_99_5"] = {{"value", c.high_quantile->value},
                            {"interval", {c.high_quantile->lower, c.high_quantile->upper}},
                            {"level", c.high_quantile->level},
                            {"block_samples", c.high_quantile->block_length},
                            {"replicates", c.high_quantile->replicates}};
    j["dominant_frequency"] = nullptr;
    if (c.frequency)
      j["dominant_frequency"] = {{"estimate", estimate(c.frequency->frequency)},
                                 {"resolution", c.frequency->resolution},
                                 {"segment_peaks", c.frequency->segment_peaks}};
    columns.push_back(j);
  }
  return {{"file", a.file.string()}, {"time_column", a.time_column}, {"window", {a.begin, a.end}},
          {"window_from", a.window_found ? "mser5" : "given"}, {"resampled", a.resampled},
          {"sample_interval", a.sample_interval}, {"samples", a.samples}, {"level", a.level},
          {"method", "mean and SD: SE from tau_int (Sokal automatic window, c = 5), t at n/tau_int; "
                     "frequency: mean of the peaks of K non-overlapping Hann segments (K = window x f / 4 periods, at "
                     "least 4, unless given), t with K-1 dof; "
                     "start-up: MSER-5 (White 1997)"},
          {"columns", columns}};
}

}  // namespace cfddem::analysis
