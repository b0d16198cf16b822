#include "solver/simulation/simulation.hpp"

#include "cfddem_source_commit.hpp"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "solver/core/atomic_output.hpp"
#include "solver/core/input_error.hpp"
#include "solver/core/size_measure.hpp"
#include "solver/coupling/coupled_solver.hpp"
#include "solver/gas/courant_exceeded.hpp"
#include "solver/io/vtk_legacy.hpp"
#include "solver/simulation/checkpoint.hpp"
#include "solver/simulation/extension_window.hpp"
#include "solver/simulation/field_average_output.hpp"
#include "solver/simulation/initial_bed.hpp"
#include "solver/simulation/memory_check.hpp"
#include "solver/simulation/probe_recorder.hpp"

namespace cfddem::simulation {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

void write_snapshot(const fs::path& folder, long index, const coupling::CoupledSolver& solver) {
  const auto& p = solver.dem().particles();
  io::write_particles_vtk(folder / fmt::format("particles_{:06d}.vtk", index), p.position, {{"radius", &p.radius}},
                          {{"velocity", &p.velocity}});
  const auto& f = solver.gas().fields();
  std::vector<core::Vec3> u(solver.gas().grid().cell_count());
  for (std::size_t n = 0; n < u.size(); ++n) u[n] = solver.gas().cell_velocity(solver.gas().grid().ijk(n));
  io::write_grid_vtk(folder / fmt::format("gas_{:06d}.vtk", index), solver.gas().grid(),
                     {{"void_fraction", &f.void_fraction}, {"pressure", &f.pressure}}, {{"gas_velocity", &u}});
}

// S_c/d_p and S_d/S_c by the rule cfddem-advise and the reports use (solver/core/size_measure.hpp),
// with both measures beside them for studies that keep one measure across a sweep.
json size_ratios_of(const scene::Scene& s) {
  const core::Length3 domain{s.domain[0], s.domain[1], s.domain[2]};
  const auto ratios = [&](core::SizeDims dims) {
    const auto r = core::size_ratios(domain, s.cells, s.particle_diameter, dims);
    return json{{"cell_to_particle", r.cell_to_particle}, {"domain_to_cell", r.domain_to_cell}};
  };
  const auto dims = core::mesh_size_dims(s.cells);
  json out = ratios(dims);
  out["size_dims"] = core::to_string(dims);
  out["size_dims_reason"] = core::mesh_size_dims_reason(dims);
  out["volume_based"] = ratios(core::SizeDims::three_d);
  out["area_based"] = ratios(core::SizeDims::two_d);
  return out;
}

json summary_of(const scene::Scene& s, const coupling::CoupledSolver& solver, const ProbeRecorder& recorder, long steps,
                long iterations, long unconverged, double wall, std::array<long, 2> builds_at_start) {
  const double particles = static_cast<double>(solver.dem().particles().size());
  json out = {{"scene", s.name},
          {"commit", CFDDEM_SOURCE_COMMIT},
          // This run's simulated time (its fluid steps, of every session of it); a run from another's
          // state starts at that state's time, so its end is end_time, not simulated_seconds.
          {"simulated_seconds", static_cast<double>(steps) * s.coupling.fluid_time_step},
          {"end_time", solver.time()},
          {"fluid_steps", steps},
          {"wall_seconds", wall},
          {"particles", solver.dem().particles().size()},
          {"particle_steps_per_second", particles * static_cast<double>(steps * s.coupling.dem_substeps) / wall},
          {"cells", s.cells},
          {"simple_iterations_per_step", static_cast<double>(iterations) / static_cast<double>(steps)},
          {"wall_seconds_by_part",
           {{"dem", solver.phase_times().dem},
            {"void_fraction", solver.phase_times().void_fraction},
            {"gas", solver.phase_times().gas},
            {"coupling", solver.phase_times().coupling}}},
          {"unconverged_steps", unconverged},
          // Since this process started (a restart or an extension counts from there): how often the
          // particles outran the skins (scene neighbour_list).
          {"neighbour_list_builds",
           {{"verlet", solver.dem().list_builds() - builds_at_start[0]}, {"near", solver.dem().near_list_builds() - builds_at_start[1]}}},
          {"statistics_window", s.statistics_window},
          {"statistics", recorder.window_statistics()}};
  out.update(size_ratios_of(s));
  return out;
}

}  // namespace

std::unique_ptr<coupling::CoupledSolver> make_solver(const scene::Scene& s, int threads) {
  auto boundaries = s.boundaries;
  if (s.inlet_ramp > 0) {
    boundaries.bottom().superficial_velocity = s.inlet_velocity * std::min(1.0, s.coupling.fluid_time_step / s.inlet_ramp);
  }
  check_memory(s);  // before the bed or the grid takes any
  const grid::StructuredGrid grid({core::Vec3::Zero(), s.domain}, s.cells);
  const coupling::GasSetup gas{grid, s.gas, boundaries, s.simple, s.convection};
  return std::make_unique<coupling::CoupledSolver>(dem::Engine(initial_bed(s), s.dem), gas, s.coupling, threads);
}

namespace {
// --out must exist or be creatable, and be writable, before anything is written (a read-only disk,
// a path through a file): bad input, exit 2.
void prepare_output_folder(const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw core::InputError("--out", out.string(), fmt::format("cannot be created ({})", ec.message()));
  if (::access(out.c_str(), W_OK) != 0)
    throw core::InputError("--out", out.string(), fmt::format("is not writable ({})", std::strerror(errno)));
}

long steps_of(double every, double dt) { return every > 0 ? std::max(1L, std::lround(every / dt)) : 0; }

// Loads another run's state into a solver built from this scene and returns where the run stands:
// at that state's time, as a whole number of this scene's fluid steps, with nothing done yet.
RunCounters start_from_state(CheckpointReader& state, const scene::Scene& s, const fs::path& file,
                             coupling::CoupledSolver& solver) {
  state.load_solver(solver);  // throws core::InputError when the particles or the grid differ
  solver.reset_phase_times();
  const double t0 = solver.time(), dt = s.coupling.fluid_time_step;
  const double steps = t0 / dt;
  if (std::abs(steps - std::round(steps)) > 1e-6)
    throw core::InputError(file.string(), fmt::format("t = {:.9g} s", t0),
                           fmt::format("is not a whole number of fluid steps of {:g} s", dt));
  RunCounters c;
  c.step = std::lround(steps);
  c.step_offset = c.step;
  c.time = t0;
  if (c.step >= std::lround(s.duration / dt))
    throw core::InputError("time.duration", fmt::format("{:g}", s.duration),
                           fmt::format("must exceed the state's time, {:.9g} s, to continue from {}", t0, file.string()));
  solver.set_inlet_velocity(s.inlet_ramp > 0 ? s.inlet_velocity * std::min(1.0, t0 / s.inlet_ramp) : s.inlet_velocity);
  return c;
}
// What an extension may change, and the window it may move to: no earlier than the run's own, and
// without times the run passed outside its window (their rows were not kept).
const std::vector<std::string> kExtensionMayChange = {"/time/duration", "/statistics/window"};

void check_extension(const scene::Scene& s, const CheckpointReader& state, const fs::path& file) {
  const double t0 = state.counters().time;
  if (!(s.duration > t0 + 0.5 * s.coupling.fluid_time_step))
    throw core::InputError("--duration", fmt::format("{:g} s", s.duration),
                           fmt::format("must exceed the finished run's {:.9g} s to extend it", t0));
  const auto saved = json::parse(state.saved_scene());
  const auto old_window = saved.at("statistics").at("window").get<std::array<double, 2>>();
  const auto& w = s.statistics_window;
  const bool averaged = s.output.field_averages || s.probes.samples_averages();
  if (averaged && std::abs(w[0] - old_window[0]) > 1e-12)
    throw core::InputError("--window", fmt::format("{:g}:{:g}", w[0], w[1]),
                           fmt::format("must start where the run's did ({:g} s): its field averages hold every "
                                       "sample from there",
                                       old_window[0]));
  if (!extension_window_fits(old_window, w, t0, s.coupling.fluid_time_step))
    throw core::InputError("--window", fmt::format("{:g}:{:g}", w[0], w[1]),
                           fmt::format("must start no earlier than the run's window {:g}:{:g} and hold none of "
                                       "{:g}-{:g} s outside it: {} kept only the rows inside it",
                                       old_window[0], old_window[1], old_window[1], t0, file.string()));
}

}  // namespace

json run_scene(const scene::Scene& s, const RunSettings& settings) {
  const std::string scene_text = scene::resolved_scene(s).dump(2) + "\n";
  const fs::path checkpoint_file = settings.out / kCheckpointFile;
  std::optional<CheckpointReader> checkpoint, initial_state;
  if (settings.restart && !settings.from_state.empty())
    throw core::InputError("--from-state", settings.from_state.string(), "cannot be combined with --restart");
  if (settings.extend && (settings.restart || !settings.from_state.empty()))
    throw core::InputError("--extend", settings.out.string(), "cannot be combined with --restart or --from-state");
  const fs::path state_file = settings.out / kStateFile;
  if (settings.extend) {
    // state.bin is written only as a run ends, and moves only when an extension ends: an extension
    // killed half-way leaves it where it was, and extending again starts from there.
    if (!fs::exists(state_file))
      throw core::InputError("DIR", settings.out.string(),
                             "must be a finished run that kept its state (state.bin; `cfddem run --keep-state`)");
    checkpoint.emplace(state_file, scene_text, kExtensionMayChange);
    check_extension(s, *checkpoint, state_file);
  }
  if (settings.restart) checkpoint.emplace(checkpoint_file, scene_text);
  if (!settings.from_state.empty()) initial_state.emplace(settings.from_state);
  prepare_output_folder(settings.out);
  // A fresh start must not leave an older run's checkpoint behind: it would not match this series.csv.
  if (!settings.restart) fs::remove(checkpoint_file);
  // A ramped inlet rises linearly from its first step to inlet_velocity at t = inlet_ramp.
  const auto inlet_at = [&](double t) { return s.inlet_velocity * std::min(1.0, t / s.inlet_ramp); };
  auto owned = make_solver(s, settings.threads);
  auto& solver = *owned;
  RunCounters done;
  if (checkpoint) done = checkpoint->counters();
  ProbeRecorder recorder(s, solver);
  if (checkpoint) checkpoint->load(solver, recorder);  // throws on a damaged checkpoint: nothing written yet
  if (settings.extend) recorder.drop_rows_outside_window();
  if (initial_state) done = start_from_state(*initial_state, s, settings.from_state, solver);
  // Only now, with every state loaded: a refused extension leaves its finished run's scene as it was.
  core::write_file_atomically(settings.out / "resolved_scene.json", scene_text);
  recorder.open_series(settings.out / "series.csv",
                       checkpoint ? std::optional<std::uintmax_t>(done.series_bytes) : std::nullopt);
  if (checkpoint && settings.notice) {
    settings.notice(fmt::format("{} from {} at t = {:.6g} s (fluid step {})", settings.extend ? "extending" : "restarting",
                                settings.extend ? state_file.string() : checkpoint_file.string(), done.time, done.step));
  }
  // An extension under way is no finished run: killed, it restarts from its checkpoints (--restart).
  if (settings.extend) fs::remove(settings.out / "summary.json");
  checkpoint.reset();
  const fs::path vtk = settings.out / "vtk";
  if (s.output.vtk_every > 0) fs::create_directories(vtk);

  // The state's list carries its run's build count; the summary counts this process's builds.
  const long verlet_builds_at_start = solver.dem().list_builds(), near_builds_at_start = solver.dem().near_list_builds();
  const auto start = std::chrono::steady_clock::now();
  const auto wall = [&] {
    return done.wall + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const double dt = s.coupling.fluid_time_step;
  const long steps = std::lround(s.duration / dt);
  const long vtk_every = steps_of(s.output.vtk_every, dt);
  const long checkpoint_every = steps_of(s.output.checkpoint_every, dt);
  RunCounters c = done;
  for (long n = c.step + 1; n <= steps; ++n) {
    if (s.inlet_ramp > 0) solver.set_inlet_velocity(inlet_at(static_cast<double>(n) * dt));
    coupling::CoupledStepReport report;
    try {
      report = solver.step();
    } catch (const std::exception& e) {
      // A first step refused by the Courant guard is the scene's time step, bad input; anything
      // else that fails in a step (the first included: particles blown out of the grid, a void
      // fraction out of range, non-finite values) is the run going wrong, and its results stay.
      if (const auto* courant = dynamic_cast<const gas::CourantExceeded*>(&e); courant && n == 1)
        throw core::InputError("scene.coupling.fluid_time_step", fmt::format("{} s", dt),
                               fmt::format("gives max |u| dt/dx = {:.3g} in the first fluid step, above "
                                           "gas.simple.courant_limit = {}: use at most {:.3g} s",
                                           courant->courant(), courant->limit(),
                                           dt * courant->limit() / courant->courant()));
      recorder.flush();
      const std::string kept =
          c.step > 0 && fs::exists(checkpoint_file)
              ? fmt::format("; the last checkpoint (fluid step {}, t = {:.6g} s) is kept in {}", c.step, c.time,
                            checkpoint_file.string())
              : std::string();
      throw RunDiverged(fmt::format("diverged in fluid step {} (t = {:.6g} s to {:.6g} s): {}{}", n, solver.time(),
                                    solver.time() + dt, e.what(), kept));
    }
    c.iterations += report.gas.iterations;
    c.unconverged += !report.gas.converged;
    if (n % s.output.series_every == 0 || n == steps) recorder.record(solver, report);
    if (vtk_every > 0 && n % vtk_every == 0) write_snapshot(vtk, n / vtk_every, solver);
    if (checkpoint_every > 0 && n % checkpoint_every == 0 && n < steps) {
      c.step = n;
      c.time = solver.time();
      c.wall = wall();
      c.series_bytes = recorder.checkpoint_bytes();
      write_checkpoint(checkpoint_file, scene_text, c, solver, recorder);
    }
    if (settings.progress) settings.progress({solver.time(), s.duration, wall(), n, report.gas.iterations, done.time, done.wall});
  }
  recorder.flush();
  if (settings.keep_state || settings.extend) {
    c.step = steps;
    c.time = solver.time();
    c.wall = wall();
    c.series_bytes = recorder.checkpoint_bytes();
    write_checkpoint(state_file, scene_text, c, solver, recorder);
  }
  json summary = summary_of(s, solver, recorder, steps - done.step_offset, c.iterations, c.unconverged, wall(),
                            {verlet_builds_at_start, near_builds_at_start});
  if (initial_state)
    summary["initial_state"] = {{"file", settings.from_state.string()}, {"time", done.time}};
  if (settings.extend) summary["extended_from"] = {{"time", done.time}, {"wall_seconds", done.wall}};
  if (const auto* average = recorder.field_average())
    summary["field_averages"] =
        write_field_averages(settings.out, s, solver.gas().grid(), *average, recorder.point_intervals());
  core::write_file_atomically(settings.out / "summary.json", summary.dump(2) + "\n");
  fs::remove(checkpoint_file);  // a finished run has its summary; the checkpoint would only take space
  return summary;
}

}  // namespace cfddem::simulation
