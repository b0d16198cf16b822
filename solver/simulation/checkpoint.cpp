#include "solver/simulation/checkpoint.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string_view>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "solver/core/atomic_output.hpp"
#include "solver/core/input_error.hpp"
#include "solver/simulation/scene_compatibility.hpp"

namespace cfddem::simulation {

namespace {

// Format 2 added the seal (solver/core/state_archive.hpp), format 3 the field averages of the probe
// recorder, format 4 the batch means of its probe points; files of the older formats are refused by
// name.
constexpr std::string_view kMagic = "cfddem checkpoint, format 4";
constexpr std::string_view kOlderMagics[] = {"cfddem checkpoint, format 1", "cfddem checkpoint, format 2",
                                             "cfddem checkpoint, format 3"};

std::string read_whole(const std::filesystem::path& file, bool restart) {
  std::ifstream in(file, std::ios::binary);
  if (!in && restart)
    throw core::InputError("--restart", file.string(), "names no checkpoint: the run folder has no readable checkpoint.bin");
  if (!in) throw core::InputError("--from-state", file.string(), "names no readable file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  std::string whole = bytes.str();
  for (const auto older : kOlderMagics)
    if (whole.find(older) == sizeof(std::uint64_t))
      throw core::InputError(file.string(), older, "was written by an older cfddem; rerun the run that wrote it");
  return whole;
}

// The JSON pointer of the first value that differs between two resolved scenes.
std::string first_difference(const std::string& saved, const std::string& current) {
  const auto a = nlohmann::json::parse(saved, nullptr, false), b = nlohmann::json::parse(current, nullptr, false);
  if (a.is_discarded() || b.is_discarded()) return "(the saved scene is damaged)";
  const auto patch = nlohmann::json::diff(a, b);
  return patch.empty() ? "(formatting only)" : patch[0].value("path", std::string("/"));
}
}  // namespace

void write_checkpoint(const std::filesystem::path& file, const std::string& scene_text, const RunCounters& c,
                      const coupling::CoupledSolver& solver, const ProbeRecorder& recorder) {
  core::StateWriter out;
  out.text(kMagic);
  out.text(scene_text);
  out.section("counters");
  out.value(c);
  recorder.save_state(out);
  solver.save_state(out);
  out.section("end");
  core::write_file_atomically(file, out.sealed());
}

CheckpointReader::CheckpointReader(const std::filesystem::path& file, const std::string& scene_text)
    : in_(read_whole(file, true), file.string()) {
  in_.section(kMagic);
  const std::string saved = saved_scene_ = in_.text();
  if (saved != scene_text && !differ_only_by_keys_added_as_before(saved, scene_text))
    throw core::InputError(file.string(), first_difference(saved, scene_text),
                           "differs between the scene of the checkpoint and this scene: restart with the same scene");
  in_.section("counters");
  counters_ = in_.value<RunCounters>();
}

CheckpointReader::CheckpointReader(const std::filesystem::path& file) : in_(read_whole(file, false), file.string()) {
  in_.section(kMagic);
  saved_scene_ = in_.text();
  in_.section("counters");
  counters_ = in_.value<RunCounters>();
}

CheckpointReader::CheckpointReader(const std::filesystem::path& file, const std::string& scene_text,
                                   const std::vector<std::string>& may_differ)
    : CheckpointReader(file) {
  const auto saved = nlohmann::json::parse(saved_scene_, nullptr, false), now = nlohmann::json::parse(scene_text, nullptr, false);
  if (saved.is_discarded() || now.is_discarded()) throw core::InputError(file.string(), "its scene", "is damaged");
  for (const auto& op : nlohmann::json::diff(saved, now)) {
    if (is_added_as_before(op)) continue;
    const std::string path = op.value("path", std::string("/"));
    const bool allowed = std::any_of(may_differ.begin(), may_differ.end(), [&](const std::string& p) {
      return path == p || path.rfind(p + "/", 0) == 0;
    });
    if (!allowed)
      throw core::InputError(file.string(), path,
                             "differs between the finished run's scene and this one: an extension changes only "
                             "time.duration and statistics.window");
  }
}

void CheckpointReader::load_solver(coupling::CoupledSolver& solver) {
  ProbeRecorder::skip_state(in_);
  solver.load_state(in_);
  in_.section("end");
  if (!in_.at_end()) throw core::InputError(in_.source(), "trailing bytes", "follow the end of the state");
}

void CheckpointReader::load_particles(coupling::CoupledSolver& solver) {
  ProbeRecorder::skip_state(in_);
  solver.load_particles(in_);
}

void CheckpointReader::load(coupling::CoupledSolver& solver, ProbeRecorder& recorder) {
  recorder.load_state(in_);
  solver.load_state(in_);
  in_.section("end");
  if (!in_.at_end()) throw core::InputError(in_.source(), "trailing bytes", "follow the end of the checkpoint");
}

}  // namespace cfddem::simulation
