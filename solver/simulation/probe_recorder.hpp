#pragma once
// The probe series of a run (series.csv) and its statistics over the statistics window
// (summary.json): cross-section pressures, local voidage, psi_m, eps extremes and clamped
// volume, bed height, granular temperature, SIMPLE iterations; the tracked particle's terms when
// the scene tracks one (tracked_particle_probe.hpp).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/core/state_archive.hpp"
#include "solver/coupling/coupled_solver.hpp"
#include "solver/io/series_writer.hpp"
#include "solver/probes/field_average.hpp"
#include "solver/scene/scene.hpp"
#include "solver/simulation/probe_point_intervals.hpp"
#include "solver/simulation/tracked_particle_probe.hpp"

namespace cfddem::simulation {

class ProbeRecorder {
 public:
  // `solver` at t = 0: a tracked particle is identified before the first step reorders the particles.
  // Nothing is written until open_series().
  ProbeRecorder(const scene::Scene& scene, const coupling::CoupledSolver& solver);
  // Creates series_file with its header, or, with `resume_bytes` (a restart), keeps its first
  // resume_bytes (checkpoint_bytes() at the checkpoint) and continues from there. A restart calls it
  // only once the whole checkpoint has loaded, so a damaged checkpoint leaves the series as it was.
  void open_series(const std::filesystem::path& series_file, std::optional<std::uintmax_t> resume_bytes = std::nullopt);

  const std::vector<std::string>& columns() const noexcept { return columns_; }
  // Reads the state after a step (never writes it) and appends a row.
  void record(const coupling::CoupledSolver& solver, const coupling::CoupledStepReport& report);
  // Mean, SD, min and max of every column over the statistics window.
  nlohmann::json window_statistics() const;
  // The cell-by-cell averages over the window, when the scene asks for them (output.field_averages
  // or probes.lines); null otherwise.
  const probes::FieldAverage* field_average() const noexcept { return field_average_ ? &*field_average_ : nullptr; }
  // The intervals of the lines' and planes' points, when the scene has any; null otherwise.
  const ProbePointIntervals* point_intervals() const noexcept { return point_intervals_ ? &*point_intervals_ : nullptr; }
  void flush();
  // Checkpoint: the length series.csv has now (flushed) and the window rows kept so far; the line
  // series' lengths go into the recorder's own state.
  std::uintmax_t checkpoint_bytes();
  void save_state(core::StateWriter& out) const;
  void load_state(core::StateReader& in);
  // After load_state for a run extended with a later statistics window: drops the saved window
  // rows this scene's window no longer holds.
  void drop_rows_outside_window();
  // Reads past a saved window of any width (a state taken from another scene's run).
  static void skip_state(core::StateReader& in);

 private:
  bool in_window(double time) const;
  const scene::Scene& scene_;
  std::optional<TrackedParticleProbe> tracked_;  // only when the scene tracks a particle
  std::vector<std::string> columns_;
  std::optional<io::SeriesWriter> writer_;  // from open_series()
  std::vector<std::vector<double>> rows_;  // in the statistics window only
  std::optional<probes::FieldAverage> field_average_;
  std::optional<ProbePointIntervals> point_intervals_;
  probes::BinnedSolids binned_;  // scratch of record()
  // line_<name>_series.csv of the lines that ask for it, with their lengths at the last checkpoint
  // (or, after load_state, where a restart continues them).
  struct LineSeries {
    std::vector<core::Vec3> points;
    std::optional<io::SeriesWriter> writer;
  };
  std::vector<LineSeries> line_series_;
  std::vector<std::uint64_t> line_series_bytes_;
};

}  // namespace cfddem::simulation
