#pragma once
// The figures the seed's studies compare, for one finished run: read from its summary.json
// (statistics over the window, cfddem run) and, for spectra, its series.csv.
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "reports/results/campaign_results.hpp"
#include "solver/core/size_measure.hpp"
#include "studies/signal/time_series.hpp"

namespace cfddem::results {

// A dominant frequency needs a few periods of a 1-5 Hz bubbling signal in the window; the
// samples of a 1 s window span a little less than 1 s, hence the slack.
inline constexpr double kMinSpectrumWindow = 1.0;     // s
inline constexpr double kSpectrumWindowSlack = 0.01;  // s

struct Frequency {
  // Hz; NaN when the window is shorter than kMinSpectrumWindow or the probe is absent
  double value = std::numeric_limits<double>::quiet_NaN();
  double resolution = std::numeric_limits<double>::quiet_NaN();  // Hz between spectral bins
};

struct RunMetrics {
  std::string id;
  // what the run was: S_c/d_p and S_d/S_c by the measure of `size_dims` (solver/core/size_measure.hpp:
  // the mesh's own rule from metrics_of, a sweep's single measure after use_sweep_size_measure)
  double cell_to_particle = 0, domain_to_cell = 0;
  core::SizeDims size_dims = core::SizeDims::three_d;
  core::SizeRatios volume_based, area_based;
  std::array<int, 3> cells{0, 0, 0};
  core::Length3 domain{0, 0, 0};  // m, the scene's domain.size
  double particle_diameter = 0;   // m
  std::string method, convection, interpolation, drag_coupling;
  std::optional<double> clamp;
  double inlet_velocity = 0;
  std::array<double, 2> statistics_window{0, 0};  // s, the run's own (an adaptive run's grows with it)
  // what it gave, over the statistics window (pressures in Pa)
  double pressure_5mm_mean = 0, pressure_45mm_mean = 0, pressure_45mm_sd = 0;
  // Their 95 % half-widths from the series over the window (studies/signal/estimate.hpp: standard
  // errors from the integrated autocorrelation time, Student's t at the effective sample size).
  double pressure_5mm_mean_half_width = std::numeric_limits<double>::quiet_NaN();
  double pressure_45mm_mean_half_width = std::numeric_limits<double>::quiet_NaN();
  double pressure_45mm_sd_half_width = std::numeric_limits<double>::quiet_NaN();
  double pressure_45mm_sd_standard_error = std::numeric_limits<double>::quiet_NaN();
  double local_pressure_max = 0;  // at the voidage probe point, 45 mm up in the reference scenes
  // Its 99.5 % quantile with the block-bootstrap 95 % interval (studies/signal/quantile_estimate.hpp):
  // a maximum grows with the window, a high quantile does not.
  double local_pressure_quantile = std::numeric_limits<double>::quiet_NaN();
  double local_pressure_quantile_lower = std::numeric_limits<double>::quiet_NaN();
  double local_pressure_quantile_upper = std::numeric_limits<double>::quiet_NaN();
  double voidage_mean = 0, voidage_sd = 0;
  double psi_m_max = 0, min_void_fraction = 0, granular_temperature_max = 0;
  double bed_height_mean = 0;
  Frequency pressure_frequency, voidage_frequency;
  // The pressure's dominant frequency as the mean of the peaks of non-overlapping segments of the
  // window, with its 95 % half-width from their spread (studies/signal/frequency_estimate.hpp, whose
  // coverage its test checks); NaN where the window is too short. The interval is this estimate's, not
  // the whole window's Welch peak's (pressure_frequency): for a broad, skewed line the two differ, so
  // judging takes frequency_centre().
  double pressure_frequency_estimate = std::numeric_limits<double>::quiet_NaN();
  double pressure_frequency_half_width = std::numeric_limits<double>::quiet_NaN();
  // The centre of the frequency's interval: the segments' estimate, the Welch peak where there is none.
  double frequency_centre() const {
    return pressure_frequency_estimate == pressure_frequency_estimate ? pressure_frequency_estimate : pressure_frequency.value;
  }
  std::string commit = "not recorded";  // summary.json "commit": the source the solver was built from
  // what it cost
  double wall_seconds = 0, simulated_seconds = 0, iterations_per_step = 0;
  double dem_seconds = std::numeric_limits<double>::quiet_NaN();  // wall time in the DEM part (summary.json)
  double wall_per_simulated() const { return simulated_seconds > 0 ? wall_seconds / simulated_seconds : 0.0; }
  // Runs of one bed do the same DEM work: wall time over DEM wall time compares their cost even
  // when the machine was shared unevenly between them.
  double wall_per_dem() const { return wall_seconds / dem_seconds; }
};

inline constexpr double kLocalPressureQuantile = 0.995;

// Throws core::InputError naming the file and key when a finished run's files lack a figure.
RunMetrics metrics_of(const RunResult& run);

// The metrics of a profile's finished runs, measured alike (use_sweep_size_measure). A run whose files
// lack a figure is left out and its message added to `unreadable`; without `unreadable` it throws.
std::vector<RunMetrics> finished_metrics(const ProfileResults& profile, std::vector<std::string>* unreadable = nullptr);

// The runs of one sweep measured alike: volume-based as soon as one grid has more than one cell in
// depth, area-based when all are one cell deep (core::sweep_size_dims).
void use_sweep_size_measure(std::vector<RunMetrics>& runs);

// Dominant frequency of a windowed series (resampled to uniform steps where it is not), and of
// column `column` of a run's series.csv over [begin, end].
Frequency dominant_frequency(signal::TimeSeries series);
// A windowed series' dominant frequency as the segments' mean peak and its 95 % half-width, the
// segments as studies/signal/frequency_estimate.hpp chooses them (four dominant periods each, at least
// four); both NaN where the window is too short.
struct SegmentFrequency {
  double value = std::numeric_limits<double>::quiet_NaN();
  double half_width = std::numeric_limits<double>::quiet_NaN();
};
SegmentFrequency segment_frequency(signal::TimeSeries series);
Frequency dominant_frequency(const std::filesystem::path& series_csv, const std::string& column, double begin,
                             double end);

}  // namespace cfddem::results
