#pragma once
// The statistics of `cfddem-study analyze`: for each column of a CSV with a time column (a cfddem
// series.csv or any other solver's probe output), over a window given or found by MSER-5, the mean
// and the SD with 95 % intervals that respect autocorrelation (studies/signal/estimate.hpp), the
// dominant frequency with its interval (frequency_estimate.hpp), tau_int and the extremes.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/signal/frequency_estimate.hpp"
#include "studies/signal/quantile_estimate.hpp"
#include "studies/signal/startup.hpp"

namespace cfddem::analysis {

struct AnalyzeRequest {
  std::string time_column = "time";
  std::vector<std::string> columns;    // empty: every column but the time
  std::optional<std::pair<double, double>> window;  // none: MSER-5 on every column, the latest cut
  std::size_t frequency_segments = 0;  // 0: signal::segments_for (four dominant periods each, at least 4)
  double level = 0.95;
};

struct ColumnStatistics {
  std::string name;
  signal::Truncation start_up;  // MSER-5 of this column over the whole series
  signal::Estimate mean, standard_deviation;
  double correlation_time = 1;  // tau_int in samples
  std::optional<signal::FrequencyEstimate> frequency;  // none for a constant column
  double minimum = 0, maximum = 0;
  // The 99.5 % quantile beside the maximum, with its block-bootstrap interval (a maximum grows with
  // the window; chi and psi_m,max of the PCM criterion are maxima). None for a constant column.
  std::optional<signal::QuantileEstimate> high_quantile;
};

inline constexpr double kHighQuantile = 0.995;

struct SeriesAnalysis {
  std::filesystem::path file;
  std::string time_column;
  double begin = 0, end = 0;   // the window used
  bool window_found = false;   // from MSER-5 rather than given
  bool resampled = false;      // unevenly sampled: put on a uniform step first (linear interpolation)
  double sample_interval = 0;  // s
  std::size_t samples = 0;     // in the window
  double level = 0.95;
  std::vector<ColumnStatistics> columns;
};

// Throws core::InputError naming the file, the column or the window for bad input.
SeriesAnalysis analyze_series(const std::filesystem::path& csv, const AnalyzeRequest& request);

nlohmann::json to_json(const SeriesAnalysis& analysis);

// "A:B" (seconds) or "auto"; throws core::InputError("--window", ...) otherwise.
std::optional<std::pair<double, double>> parse_window(const std::string& text);

}  // namespace cfddem::analysis
