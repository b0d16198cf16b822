#include "reports/results/experiment.hpp"

#include <algorithm>
#include <cstdlib>

#include "studies/signal/estimate.hpp"
#include "studies/signal/frequency_estimate.hpp"
#include "studies/signal/summary.hpp"
#include "studies/signal/welch_spectrum.hpp"

namespace cfddem::results {

std::filesystem::path validation_data_folder() {
  const char* own = std::getenv("CFDDEM_VALIDATION_DATA");
  return own && *own ? std::filesystem::path(own) : std::filesystem::path(CFDDEM_VALIDATION_DATA);
}

ExperimentalPressure read_experimental_pressure(const std::filesystem::path& folder) {
  const auto dir = folder / "vanwachem2001";
  ExperimentalPressure e;
  e.relative_pressure = signal::read_csv_columns(dir / "relative_pressure.csv", "t", "p");
  // Digitised points crowd where the trace bends (at its peaks): statistics are taken over
  // time, on the trace resampled uniformly, not over the points.
  const auto uniform = signal::resample_uniform(e.relative_pressure, 1e-3);
  e.sd = signal::summarize(uniform.values).standard_deviation;
  e.sd_estimate = signal::standard_deviation_with_uncertainty(uniform.values);
  e.sd_standard_error = e.sd_estimate.standard_error;
  e.frequency_estimate = signal::dominant_frequency_with_uncertainty(uniform.values, 1e3).frequency;
  const auto spectrum = signal::welch_spectrum(uniform.values, 1e3);
  e.trace_frequency = signal::dominant_peak(spectrum, 0.5 * spectrum.resolution).frequency;
  const auto psd = signal::read_csv_columns(dir / "psd.csv", "f", "PSD");
  const auto peak = std::max_element(psd.values.begin(), psd.values.end()) - psd.values.begin();
  e.spectrum_peak_frequency = psd.time[static_cast<std::size_t>(peak)];
  return e;
}

}  // namespace cfddem::results
