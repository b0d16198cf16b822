#include "solver/simulation/probe_recorder.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "solver/interpolation/trilinear.hpp"
#include "solver/probes/bed_height.hpp"
#include "solver/probes/cross_section.hpp"
#include "solver/probes/granular_temperature.hpp"
#include "solver/simulation/probe_points.hpp"

namespace cfddem::simulation {

namespace {

std::vector<std::string> column_names(const scene::Scene& s) {
  std::vector<std::string> c{"time", "inlet_velocity"};
  for (const double z : s.probes.pressure_heights) c.push_back(fmt::format("pressure_z{:g}mm", z * 1e3));
  for (std::size_t i = 0; i < s.probes.voidage_points.size(); ++i) c.push_back(fmt::format("voidage_point{}", i));
  // The local pressure at the same points: the seed's chi compares its peaks (Fig. 4).
  for (std::size_t i = 0; i < s.probes.voidage_points.size(); ++i) c.push_back(fmt::format("pressure_point{}", i));
  for (const char* name : {"psi_m", "mass_balance_error", "interphase_imbalance", "interphase_boundary_share",
                           "min_void_fraction_unclamped", "max_void_fraction", "clamped_volume",
                           "clamped_cells", "max_pressure", "bed_height", "granular_temperature_max",
                           "simple_iterations", "simple_converged"}) {
    c.emplace_back(name);
  }
  if (s.probes.tracked_particle) c.insert(c.end(), TrackedParticleProbe::columns().begin(), TrackedParticleProbe::columns().end());
  return c;
}

// Checked before series.csv is opened, so a bad index leaves no file behind.
std::optional<TrackedParticleProbe> tracked_probe(const scene::Scene& s, const coupling::CoupledSolver& solver) {
  if (!s.probes.tracked_particle) return std::nullopt;
  return TrackedParticleProbe(solver, *s.probes.tracked_particle, s.gas.viscosity);
}

}  // namespace

ProbeRecorder::ProbeRecorder(const scene::Scene& scene, const coupling::CoupledSolver& solver)
    : scene_(scene), tracked_(tracked_probe(scene, solver)), columns_(column_names(scene)) {
  if (scene.output.field_averages || scene.probes.samples_averages()) field_average_.emplace(solver.gas().grid());
  if (scene.probes.samples_averages()) point_intervals_.emplace(scene.probes);
  for (const auto& line : scene.probes.lines) {
    if (!line.series) continue;
    LineSeries series;
    for (const auto& point : line_points(line)) series.points.push_back(point.x);
    line_series_.push_back(std::move(series));
  }
  line_series_bytes_.assign(line_series_.size(), 0);
}

void ProbeRecorder::open_series(const std::filesystem::path& series_file, std::optional<std::uintmax_t> resume_bytes) {
  if (resume_bytes) writer_.emplace(series_file, columns_, *resume_bytes);
  else writer_.emplace(series_file, columns_);
  std::size_t i = 0;
  for (const auto& line : scene_.probes.lines) {
    if (!line.series) continue;
    std::vector<std::string> columns{"time"};
    for (int k = 0; k < line.points; ++k) columns.push_back(fmt::format("void_fraction_{}", k));
    for (int k = 0; k < line.points; ++k) columns.push_back(fmt::format("pressure_{}", k));
    const auto file = series_file.parent_path() / ("line_" + line.name + "_series.csv");
    auto& w = line_series_[i].writer;
    if (resume_bytes) w.emplace(file, columns, line_series_bytes_[i]);
    else w.emplace(file, columns);
    ++i;
  }
}

void ProbeRecorder::flush() {
  writer_->flush();
  for (auto& l : line_series_) l.writer->flush();
}

std::uintmax_t ProbeRecorder::checkpoint_bytes() {
  for (std::size_t i = 0; i < line_series_.size(); ++i) line_series_bytes_[i] = line_series_[i].writer->bytes_written();
  return writer_->bytes_written();
}

void ProbeRecorder::save_state(core::StateWriter& out) const {
  out.section("probes.window_rows");
  out.value(static_cast<std::uint64_t>(rows_.size()));
  for (const auto& row : rows_) out.values(row);
  out.section("probes.field_averages");
  out.value(static_cast<std::uint8_t>(field_average_ ? 1 : 0));
  if (field_average_) field_average_->save_state(out);
  out.section("probes.point_intervals");
  out.value(static_cast<std::uint8_t>(point_intervals_ ? 1 : 0));
  if (point_intervals_) point_intervals_->save_state(out);
  out.section("probes.line_series");
  out.values(line_series_bytes_);
}

void ProbeRecorder::load_state(core::StateReader& in) {
  in.section("probes.window_rows");
  const auto count = in.value<std::uint64_t>();
  rows_.clear();
  for (std::uint64_t k = 0; k < count; ++k) {  // row by row: a damaged count fails as truncated
    in.values(rows_.emplace_back(), "probe window row", static_cast<long>(columns_.size()));
  }
  in.section("probes.field_averages");
  const bool saved = in.value<std::uint8_t>() != 0;
  if (saved != field_average_.has_value())
    throw core::InputError(in.source(), saved ? "field averages" : "no field averages",
                           "were kept by the run that wrote this state, unlike this scene (output.field_averages, "
                           "probes.lines)");
  if (field_average_) field_average_->load_state(in);
  in.section("probes.point_intervals");
  if ((in.value<std::uint8_t>() != 0) != point_intervals_.has_value())
    throw core::InputError(in.source(), "probe lines and planes", "differ from this scene's (probes.lines, probes.planes)");
  if (point_intervals_) point_intervals_->load_state(in);
  in.section("probes.line_series");
  in.values(line_series_bytes_, "line series", static_cast<long>(line_series_.size()));
}

bool ProbeRecorder::in_window(double t) const {
  const auto& w = scene_.statistics_window;
  return t >= w[0] - 1e-12 && t <= w[1] + 1e-12;
}

void ProbeRecorder::drop_rows_outside_window() {
  rows_.erase(std::remove_if(rows_.begin(), rows_.end(), [&](const std::vector<double>& row) { return !in_window(row[0]); }),
              rows_.end());
}

void ProbeRecorder::record(const coupling::CoupledSolver& solver, const coupling::CoupledStepReport& r) {
  const auto& g = solver.gas().grid();
  const auto& f = solver.gas().fields();
  const auto& p = solver.dem().particles();
  std::vector<double> row{r.time, solver.inlet_velocity()};
  for (const double z : scene_.probes.pressure_heights) row.push_back(probes::cross_section_average(g, f.pressure, z));
  for (const auto& x : scene_.probes.voidage_points) row.push_back(probes::cell_value_at(g, f.void_fraction, x));
  for (const auto& x : scene_.probes.voidage_points) row.push_back(probes::cell_value_at(g, f.pressure, x));
  const auto theta = probes::granular_temperature(g, p.position, p.velocity);
  const gas::MassFlow& m = r.gas.mass_flow;
  const double balance = m.inlet > 0 ? std::abs(m.inlet - m.outlet - m.storage_rate) / m.inlet : 0.0;
  row.insert(row.end(), {r.gas.psi_m, balance, r.interphase_imbalance(), r.interphase_boundary_share(),
                         r.min_void_fraction_unclamped, r.max_void_fraction, r.clamped_volume,
                         static_cast<double>(r.clamped_cells), probes::extremes(f.pressure).maximum,
                         probes::bed_height(p.position, scene_.particle_diameter / 2, 0.0,
                                            scene_.probes.bed_height_quantile),
                         theta.maximum, static_cast<double>(r.gas.iterations), r.gas.converged ? 1.0 : 0.0});
  if (tracked_) {
    const auto terms = tracked_->sample(solver);
    row.insert(row.end(), terms.begin(), terms.end());
  }
  writer_->append(row);
  if (!line_series_.empty()) {
    const interpolation::Trilinear at;  // as the field averages' lines are sampled
    for (auto& l : line_series_) {
      std::vector<double> values{r.time};
      for (const auto& x : l.points) values.push_back(at.at(g, f.void_fraction, x));
      for (const auto& x : l.points) values.push_back(at.at(g, f.pressure, x));
      l.writer->append(values);
    }
  }
  if (!in_window(r.time)) return;
  rows_.push_back(std::move(row));
  if (field_average_) {
    std::vector<core::Vec3> u(g.cell_count());
    for (std::size_t n = 0; n < u.size(); ++n) u[n] = solver.gas().cell_velocity(g.ijk(n));
    probes::bin_solids(g, {p.position, p.velocity, p.radius}, binned_);
    field_average_->add({f.void_fraction, f.pressure, u}, binned_);
    if (point_intervals_) point_intervals_->add(g, f.void_fraction, f.pressure, u, binned_);
  }
}

void ProbeRecorder::skip_state(core::StateReader& in) {
  in.section("probes.window_rows");
  const auto count = in.value<std::uint64_t>();
  std::vector<double> row;
  for (std::uint64_t k = 0; k < count; ++k) in.values(row, "probe window row");
  in.section("probes.field_averages");
  if (in.value<std::uint8_t>() != 0) {
    in.section("probes.field_average");
    (void)in.value<std::uint64_t>();
    std::vector<double> scalars;
    std::vector<core::Vec3> vectors;
    for (int k = 0; k < 5; ++k) in.values(scalars, "field average");
    for (int k = 0; k < 4; ++k) in.values(vectors, "field average");
  }
  in.section("probes.point_intervals");
  if (in.value<std::uint8_t>() != 0) probes::BatchMeans::skip_state(in);
  in.section("probes.line_series");
  std::vector<std::uint64_t> bytes;
  in.values(bytes, "line series");
}

nlohmann::json ProbeRecorder::window_statistics() const {
  nlohmann::json out = nlohmann::json::object();
  const auto n = static_cast<double>(rows_.size());
  for (std::size_t c = 1; c < columns_.size(); ++c) {
    if (rows_.empty()) break;
    double mean = 0, lo = rows_[0][c], hi = rows_[0][c];
    for (const auto& row : rows_) {
      mean += row[c];
      lo = std::min(lo, row[c]);
      hi = std::max(hi, row[c]);
    }
    mean /= n;
    double square = 0;
    for (const auto& row : rows_) square += (row[c] - mean) * (row[c] - mean);
    out[columns_[c]] = {{"mean", mean}, {"sd", rows_.size() > 1 ? std::sqrt(square / (n - 1)) : 0.0},
                        {"min", lo}, {"max", hi}};
  }
  return out;
}

}  // namespace cfddem::simulation
