#pragma once
// A sampled signal (pressure, voidage, bed height) and the windowing and resampling the
// studies apply before statistics and spectra.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace cfddem::signal {

struct TimeSeries {
  std::vector<double> time;    // s, strictly increasing
  std::vector<double> values;

  std::size_t size() const noexcept { return time.size(); }
  double duration() const { return time.empty() ? 0.0 : time.back() - time.front(); }
};

// Throws core::InputError(name, ...) unless times are finite and strictly increasing,
// values finite, and both of one length with at least two samples.
void validate(const TimeSeries& series, std::string_view name);

// The samples with begin <= t <= end (the statistics window, e.g. 5-10 s).
TimeSeries window(const TimeSeries& series, double begin, double end);

// True when every step is within `tolerance` (relative) of the mean step.
bool is_uniform(const TimeSeries& series, double tolerance = 1e-6);

// Linear interpolation onto t0, t0 + dt, ... <= t_end: how digitised, unevenly spaced
// traces are put on the uniform sampling a spectrum needs.
TimeSeries resample_uniform(const TimeSeries& series, double dt);

// Two columns of a CSV file with a header line, e.g. ("t", "p") of the validation data.
TimeSeries read_csv_columns(const std::filesystem::path& path, std::string_view time_column,
                            std::string_view value_column);

}  // namespace cfddem::signal
