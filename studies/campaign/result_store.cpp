#include "studies/campaign/result_store.hpp"

#include <unistd.h>

#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "solver/core/atomic_output.hpp"
#include "solver/core/input_error.hpp"
#include "solver/core/json_object.hpp"

namespace cfddem::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

std::string_view to_string(RunState s) {
  switch (s) {
    case RunState::pending: return "pending";
    case RunState::done: return "done";
    case RunState::failed: return "failed";
  }
  return "?";
}

json campaign_identity(const CampaignSpec& c) {
  json axes = json::array();
  for (const auto& a : c.axes) axes.push_back({{"name", a.name}, {"path", a.path}, {"values", a.values}});
  // Description and study kind are for reports; they do not change which results belong.
  // The whole fingerprint decides; its two parts say which changed when a campaign is edited.
  return {{"name", c.name},
          {"fingerprint", stable_hash({{"scene", c.base_scene}, {"axes", axes}})},
          {"scene_fingerprint", stable_hash(c.base_scene)},
          {"axes_fingerprint", stable_hash(axes)},
          {"description", c.description},
          {"study", c.study}};
}

ResultStore::ResultStore(fs::path root, std::string profile) : root_(std::move(root)), profile_(std::move(profile)) {}

fs::path ResultStore::done_dir(const std::string& id) const { return root_ / profile_ / "runs" / id; }
fs::path ResultStore::failed_dir(const std::string& id) const { return root_ / profile_ / "failed" / id; }
namespace {
constexpr const char* kCheckpoint = "checkpoint.bin";  // simulation/checkpoint.hpp, written by `cfddem run`
constexpr const char* kState = "state.bin";            // written as a kept-state segment ends (--keep-state)

// When a staging folder last saved something a later attempt can go on from: a checkpoint, or the
// state an adaptive run's finished segment kept; nullopt when neither.
std::optional<fs::file_time_type> resumable_since(const fs::path& folder) {
  std::optional<fs::file_time_type> newest;
  std::error_code ec;
  for (const char* file : {kCheckpoint, kState}) {
    const auto t = fs::last_write_time(folder / file, ec);
    if (!ec && (!newest || t > *newest)) newest = t;
  }
  return newest;
}

// The run id of a staging folder "<id>.<pid>".
std::string run_of_staging(const fs::path& folder) {
  const std::string name = folder.filename().string();
  return name.substr(0, name.rfind('.'));
}
}  // namespace

fs::path ResultStore::staging_dir(const std::string& id) const {
  const fs::path staging = root_ / profile_ / "staging";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(staging, ec))
    if (run_of_staging(e.path()) == id && resumable_since(e.path())) return e.path();
  return staging / fmt::format("{}.{}", id, ::getpid());
}

std::optional<fs::path> ResultStore::in_progress_dir(const std::string& id) const {
  std::optional<fs::path> newest;
  fs::file_time_type newest_time;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(root_ / profile_ / "staging", ec)) {
    if (run_of_staging(e.path()) != id) continue;
    std::error_code t_ec;
    const auto t = fs::last_write_time(e.path() / "log.txt", t_ec);
    const auto when = t_ec ? fs::last_write_time(e.path(), t_ec) : t;
    if (!newest || when > newest_time) newest = e.path(), newest_time = when;
  }
  return newest;
}

bool ResultStore::check_claim(const CampaignSpec& c) const {
  const fs::path marker = root_ / "campaign.json";
  if (fs::exists(marker)) {
    const json stored = core::read_json_file(marker, "--out");
    const json identity = campaign_identity(c);
    if (stored.value("fingerprint", "") != identity["fingerprint"]) {
      const std::string name = stored.value("name", "?");
      if (name != c.name)
        throw core::InputError("--out", root_.string(),
                               fmt::format("holds results of another campaign ('{}'); choose a new folder", name));
      const bool scene = stored.value("scene_fingerprint", "") != identity["scene_fingerprint"];
      const bool axes = stored.value("axes_fingerprint", "") != identity["axes_fingerprint"];
      const std::string what = scene && axes ? "its base scene and its axes"
                               : axes        ? "its axes (their names, paths or values)"
                               : scene       ? "its base scene"
                                             : "its base scene or its axes";
      throw core::InputError("--out", root_.string(),
                             fmt::format("holds results of campaign '{}' as it was before {} changed: they would not be "
                                         "this campaign's runs; give a new --out (or restore the campaign as it was "
                                         "to continue it)",
                                         name, what));
    }
    return true;
  }
  if (fs::exists(root_) && !fs::is_empty(root_)) {
    throw core::InputError("--out", root_.string(), "is a non-empty folder that holds no campaign");
  }
  return false;
}

void ResultStore::claim(const CampaignSpec& c) const {
  if (check_claim(c)) return;
  const fs::path marker = root_ / "campaign.json";
  const json identity = campaign_identity(c);
  fs::create_directories(root_);
  core::write_file_atomically(marker, identity.dump(2) + "\n");
}

void ResultStore::sweep_staging() const {
  const fs::path staging = root_ / profile_ / "staging";
  std::error_code ec;
  // run id -> the staging folder that saved something to go on from last, and when
  std::map<std::string, std::pair<fs::path, fs::file_time_type>> newest;
  std::vector<fs::path> folders;
  for (const auto& e : fs::directory_iterator(staging, ec)) {
    folders.push_back(e.path());
    const auto since = resumable_since(e.path());
    if (!since) continue;
    auto [best, fresh] = newest.try_emplace(run_of_staging(e.path()), e.path(), *since);
    if (!fresh && *since > best->second.second) best->second = {e.path(), *since};
  }
  for (const auto& f : folders)
    if (const auto best = newest.find(run_of_staging(f)); best == newest.end() || best->second.first != f)
      fs::remove_all(f, ec);
}

RunState ResultStore::state(const std::string& id) const {
  if (fs::exists(done_dir(id))) return RunState::done;
  if (fs::exists(failed_dir(id))) return RunState::failed;
  return RunState::pending;
}

std::vector<RunRecord> ResultStore::records(const std::vector<PlannedRun>& plan) const {
  std::vector<RunRecord> out;
  for (const auto& r : plan) {
    RunRecord rec{r.id, state(r.id), json::object()};
    const fs::path dir = rec.state == RunState::done ? done_dir(r.id) : failed_dir(r.id);
    if (rec.state != RunState::pending && fs::exists(dir / "run.json")) rec.run = core::read_json_file(dir / "run.json", "run.json");
    out.push_back(std::move(rec));
  }
  return out;
}

void ResultStore::finish(const fs::path& staging, const std::string& id, bool ok) const {
  const fs::path target = ok ? done_dir(id) : failed_dir(id);
  fs::create_directories(target.parent_path());
  std::error_code ec;
  if (fs::exists(target)) fs::remove_all(target, ec);  // an earlier failed attempt
  fs::rename(staging, target);
  if (ok && fs::exists(failed_dir(id))) fs::remove_all(failed_dir(id), ec);
}

}  // namespace cfddem::campaign
