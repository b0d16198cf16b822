#include "reports/results/under_way_readings.hpp"

#include <cmath>

#include "reports/results/run_metrics.hpp"
#include "solver/core/input_error.hpp"
#include "studies/signal/estimate.hpp"
#include "studies/signal/time_series.hpp"

namespace cfddem::results {

UnderWayReadings readings_of(const UnderWayRun& run) {
  const auto scene_file = (run.folder / "resolved_scene.json").string();
  if (!run.scene.is_object() || !run.scene.contains("statistics") || !run.scene.at("statistics").contains("window"))
    throw core::InputError(scene_file, "statistics.window", "is missing (not a cfddem run of this version?)");
  UnderWayReadings r;
  r.window = {run.scene.at("statistics").at("window").at(0).get<double>(), run.series_until};
  const auto p45 = signal::window(signal::read_csv_columns(run.folder / "series.csv", "time", "pressure_z45mm"),
                                  r.window[0], r.window[1]);
  if (p45.size() < 8) return r;
  const auto mean = signal::mean_with_uncertainty(p45.values);
  const auto sd = signal::standard_deviation_with_uncertainty(p45.values);
  r.pressure_45mm_mean = mean.value;
  r.pressure_45mm_mean_half_width = mean.half_width();
  r.pressure_45mm_sd = sd.value;
  r.pressure_45mm_sd_half_width = sd.half_width();
  const auto segments = segment_frequency(p45);  // the finished runs' frequency_centre()
  r.pressure_frequency = std::isfinite(segments.value) ? segments.value : dominant_frequency(p45).value;
  r.pressure_frequency_half_width = segments.half_width;
  return r;
}

}  // namespace cfddem::results
