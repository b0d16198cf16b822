#include "reports/results/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "solver/core/csv.hpp"
#include "solver/core/input_error.hpp"
#include "studies/signal/estimate.hpp"
#include "studies/signal/frequency_estimate.hpp"
#include "studies/signal/quantile_estimate.hpp"
#include "studies/signal/time_series.hpp"
#include "studies/signal/welch_spectrum.hpp"

namespace cfddem::results {

using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const json& key(const json& object, const std::string& name, const RunResult& run, const char* file) {
  if (!object.is_object() || !object.contains(name)) {
    throw core::InputError((run.folder / file).string(), name, "is missing (not a cfddem run of this version?)");
  }
  return object.at(name);
}

double stat(const RunResult& run, const std::string& column, const char* which) {
  const json& stats = key(run.summary, "statistics", run, "summary.json");
  if (!stats.contains(column)) return kNaN;  // a scene without that probe
  return stats.at(column).at(which).get<double>();
}

void use_size_dims(RunMetrics& m, core::SizeDims dims) {
  const auto& r = dims == core::SizeDims::three_d ? m.volume_based : m.area_based;
  m.size_dims = dims;
  m.cell_to_particle = r.cell_to_particle;
  m.domain_to_cell = r.domain_to_cell;
}

// A grid axis's plan records the ratios it realised by the one measure its sweep uses
// (studies/campaign/grid_target.hpp); the measure that reproduces them is the sweep's.
std::optional<core::SizeDims> planned_size_dims(const RunResult& run, const RunMetrics& m) {
  if (!run.parameters.is_object()) return std::nullopt;
  for (const auto& [axis, p] : run.parameters.items()) {
    if (!p.is_object() || !p.contains("cell_to_particle") || !p.at("cell_to_particle").is_number()) continue;
    const double planned = p.at("cell_to_particle").get<double>();
    const auto near = [&](double x) { return std::abs(x / planned - 1.0) < 1e-9; };
    if (near(m.volume_based.cell_to_particle)) return core::SizeDims::three_d;
    if (near(m.area_based.cell_to_particle)) return core::SizeDims::two_d;
  }
  return std::nullopt;
}

void describe(const RunResult& run, RunMetrics& m) {
  const json& s = run.scene;
  const json& vf = key(s, "void_fraction", run, "resolved_scene.json");
  m.method = vf.at("method").get<std::string>();
  if (vf.contains("clamp") && vf.at("clamp").is_number()) m.clamp = vf.at("clamp").get<double>();
  const json& gas = key(s, "gas", run, "resolved_scene.json");
  m.convection = gas.at("convection").get<std::string>();
  m.inlet_velocity = gas.at("inlet_velocity").get<double>();
  const json& coupling = key(s, "coupling", run, "resolved_scene.json");
  m.interpolation = coupling.at("interpolation").get<std::string>();
  m.drag_coupling = coupling.at("drag_coupling").get<std::string>();
  m.cells = key(run.summary, "cells", run, "summary.json").get<std::array<int, 3>>();
  // Both measures from the scene itself, so that results written before summary.json named its
  // measure read alike.
  const auto domain = key(key(s, "domain", run, "resolved_scene.json"), "size", run, "resolved_scene.json");
  const double d_p = key(key(s, "particles", run, "resolved_scene.json"), "diameter", run, "resolved_scene.json").get<double>();
  const auto size = domain.get<core::Length3>();
  m.domain = size;
  m.particle_diameter = d_p;
  m.volume_based = core::size_ratios(size, m.cells, d_p, core::SizeDims::three_d);
  m.area_based = core::size_ratios(size, m.cells, d_p, core::SizeDims::two_d);
  use_size_dims(m, planned_size_dims(run, m).value_or(core::mesh_size_dims(m.cells)));
}

// Whether the CSV's header names `column` (a scene without that probe writes none; its summary
// may still carry the statistic from an older layout).
bool has_column(const std::filesystem::path& csv, const std::string& column) {
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  if (!header.empty() && header.back() == '\r') header.pop_back();
  const auto fields = core::split_csv_record(header, csv.string() + ":1");
  return std::find(fields.begin(), fields.end(), column) != fields.end();
}

}  // namespace

SegmentFrequency segment_frequency(signal::TimeSeries series) {
  if (series.size() < 64 || series.duration() < kMinSpectrumWindow - kSpectrumWindowSlack) return {};
  if (!signal::is_uniform(series, 1e-3))
    series = signal::resample_uniform(series, series.duration() / static_cast<double>(series.size() - 1));
  const double rate = static_cast<double>(series.size() - 1) / series.duration();
  try {
    // Peaks from half a segment bin up, as dominant_frequency takes them from half a window bin.
    const auto f = signal::dominant_frequency_with_uncertainty(series.values, rate).frequency;
    return {f.value, f.half_width()};
  } catch (const std::invalid_argument&) {
    return {};
  }
}

Frequency dominant_frequency(const std::filesystem::path& series_csv, const std::string& column, double begin,
                             double end) {
  return dominant_frequency(signal::window(signal::read_csv_columns(series_csv, "time", column), begin, end));
}

Frequency dominant_frequency(signal::TimeSeries series) {
  if (series.size() < 16) return {kNaN, kNaN};
  if (!signal::is_uniform(series, 1e-3)) {
    series = signal::resample_uniform(series, series.duration() / static_cast<double>(series.size() - 1));
  }
  const double rate = static_cast<double>(series.size() - 1) / series.duration();
  const auto spectrum = signal::welch_spectrum(series.values, rate);
  if (series.duration() < kMinSpectrumWindow - kSpectrumWindowSlack) return {kNaN, spectrum.resolution};
  return {signal::dominant_peak(spectrum, 0.5 * spectrum.resolution).frequency, spectrum.resolution};
}

RunMetrics metrics_of(const RunResult& run) {
  RunMetrics m;
  m.id = run.id;
  describe(run, m);
  m.pressure_5mm_mean = stat(run, "pressure_z5mm", "mean");
  m.pressure_45mm_mean = stat(run, "pressure_z45mm", "mean");
  m.pressure_45mm_sd = stat(run, "pressure_z45mm", "sd");
  m.local_pressure_max = stat(run, "pressure_point0", "max");
  m.voidage_mean = stat(run, "voidage_point0", "mean");
  m.voidage_sd = stat(run, "voidage_point0", "sd");
  m.psi_m_max = stat(run, "psi_m", "max");
  m.min_void_fraction = stat(run, "min_void_fraction_unclamped", "min");
  m.granular_temperature_max = stat(run, "granular_temperature_max", "mean");
  m.bed_height_mean = stat(run, "bed_height", "mean");
  if (run.summary.contains("wall_seconds_by_part")) {
    m.dem_seconds = run.summary.at("wall_seconds_by_part").value("dem", m.dem_seconds);
  }
  if (run.summary.contains("commit")) m.commit = run.summary.at("commit").get<std::string>();
  m.wall_seconds = key(run.summary, "wall_seconds", run, "summary.json").get<double>();
  m.simulated_seconds = key(run.summary, "simulated_seconds", run, "summary.json").get<double>();
  m.iterations_per_step = key(run.summary, "simple_iterations_per_step", run, "summary.json").get<double>();
  const auto window = key(run.summary, "statistics_window", run, "summary.json").get<std::array<double, 2>>();
  m.statistics_window = window;
  const auto series = run.folder / "series.csv";
  if (std::isfinite(m.pressure_45mm_mean)) {  // the column read once for its frequency and its intervals
    const auto p45 = signal::window(signal::read_csv_columns(series, "time", "pressure_z45mm"), window[0], window[1]);
    m.pressure_frequency = dominant_frequency(p45);
    const auto segments = segment_frequency(p45);
    m.pressure_frequency_estimate = segments.value;
    m.pressure_frequency_half_width = segments.half_width;
    if (p45.size() >= 8) {
      m.pressure_45mm_mean_half_width = signal::mean_with_uncertainty(p45.values).half_width();
      const auto sd = signal::standard_deviation_with_uncertainty(p45.values);
      m.pressure_45mm_sd_half_width = sd.half_width();
      m.pressure_45mm_sd_standard_error = sd.standard_error;
    }
  }
  if (std::isfinite(m.local_pressure_max) && has_column(series, "pressure_point0")) {
    const auto local = signal::window(signal::read_csv_columns(series, "time", "pressure_point0"), window[0], window[1]);
    if (local.size() >= 10) {
      const auto q = signal::quantile_with_uncertainty(local.values, kLocalPressureQuantile, 0.95, 500);
      m.local_pressure_quantile = q.value;
      m.local_pressure_quantile_lower = q.lower;
      m.local_pressure_quantile_upper = q.upper;
    }
  }
  if (std::isfinite(m.pressure_5mm_mean)) {
    const auto p5 = signal::window(signal::read_csv_columns(series, "time", "pressure_z5mm"), window[0], window[1]);
    if (p5.size() >= 8) m.pressure_5mm_mean_half_width = signal::mean_with_uncertainty(p5.values).half_width();
  }
  if (std::isfinite(m.voidage_mean)) m.voidage_frequency = dominant_frequency(series, "voidage_point0", window[0], window[1]);
  return m;
}

void use_sweep_size_measure(std::vector<RunMetrics>& runs) {
  // Runs of a grid axis carry their sweep's measure already; only a sweep measured two ways (grids
  // changed by scene patches, one and two cells deep) is brought to one.
  const bool mixed = std::any_of(runs.begin(), runs.end(), [&](const RunMetrics& r) { return r.size_dims != runs.front().size_dims; });
  if (!mixed) return;
  std::vector<core::Count3> grids;
  for (const auto& r : runs) grids.push_back(r.cells);
  const auto dims = core::sweep_size_dims(grids);
  for (auto& r : runs) use_size_dims(r, dims);
}

std::vector<RunMetrics> finished_metrics(const ProfileResults& p, std::vector<std::string>* unreadable) {
  std::vector<RunMetrics> out;
  for (const auto& r : p.runs) {
    if (r.state != "done") continue;
    try {
      out.push_back(metrics_of(r));
    } catch (const core::InputError& e) {
      if (!unreadable) throw;
      unreadable->push_back(e.what());
    }
  }
  use_sweep_size_measure(out);
  return out;
}

}  // namespace cfddem::results
