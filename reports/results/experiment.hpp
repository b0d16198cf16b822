#pragma once
// The experimental reference of the reference bed: van Wachem et al. (2001), digitised
// (validation-data/vanwachem2001/, provenance in its README). Treated as the 0.9 m/s case,
// as that README says.
#include <filesystem>
#include <vector>

#include "studies/signal/estimate.hpp"
#include "studies/signal/time_series.hpp"

namespace cfddem::results {

struct ExperimentalPressure {
  signal::TimeSeries relative_pressure;  // 45 mm above the distributor, about its mean, Pa
  double sd = 0;                         // Pa, of the trace resampled to 1 kHz
  double sd_standard_error = 0;          // Pa, its sampling standard error (studies/signal/estimate.hpp)
  double trace_frequency = 0;            // Hz, Welch peak of the trace resampled to 1 kHz
  // The SD and the dominant frequency with the intervals the runs' own get (studies/signal: the
  // autocorrelation-corrected SD; the mean of segment peaks, three segments of 1 s at 2.14 Hz), so
  // that the 3 s trace is not taken as exact.
  signal::Estimate sd_estimate, frequency_estimate;
  double spectrum_peak_frequency = 0;    // Hz, the largest value of the published PSD (psd.csv)
};

// The folder compiled in (the repository's validation-data/), or $CFDDEM_VALIDATION_DATA.
std::filesystem::path validation_data_folder();

// Throws core::InputError naming the file when it is missing or malformed.
ExperimentalPressure read_experimental_pressure(const std::filesystem::path& folder = validation_data_folder());

}  // namespace cfddem::results
