#include "reports/results/campaign_results.hpp"

#include <algorithm>
#include <optional>

#include "solver/core/input_error.hpp"
#include "solver/core/json_object.hpp"

namespace cfddem::results {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json read_if_present(const fs::path& file) {
  return fs::exists(file) ? core::read_json_file(file, file.string()) : json();
}

RunResult read_run(const fs::path& profile_dir, const json& planned) {
  RunResult r;
  r.id = planned.at("id").get<std::string>();
  r.parameters = planned.at("parameters");
  r.state = "pending";
  for (const char* state : {"runs", "failed"}) {
    const fs::path folder = profile_dir / state / r.id;
    if (!fs::is_directory(folder)) continue;
    r.folder = folder;
    r.state = std::string(state) == "runs" ? "done" : "failed";
    const json run = read_if_present(folder / "run.json");
    if (run.is_object()) {
      r.diagnosis = run.value("diagnosis", "");
      r.wall_seconds = run.value("wall_seconds", 0.0);
    }
    r.adaptive = read_if_present(folder / "adaptive.json");
    if (r.state == "done") {
      r.scene = read_if_present(folder / "resolved_scene.json");
      r.summary = read_if_present(folder / "summary.json");
      if (!r.summary.is_object()) r.state = "failed", r.diagnosis = "finished without summary.json";
    }
    break;
  }
  return r;
}

std::optional<UnderWayRun> read_under_way(const fs::path& profile_dir, const RunResult& pending) {
  const fs::path folder = profile_dir / "in_progress" / pending.id;
  const json note = read_if_present(folder / "in_progress.json");
  if (!note.is_object() || !fs::exists(folder / "series.csv")) return std::nullopt;
  core::JsonObject fields(note, (folder / "in_progress.json").string());
  return UnderWayRun{pending.id, pending.parameters, read_if_present(folder / "resolved_scene.json"), folder,
                     fields.positive("series_until")};
}

ProfileResults read_profile(const fs::path& profile_dir) {
  ProfileResults p;
  p.name = profile_dir.filename().string();
  const json plan = core::read_json_file(profile_dir / "plan.json", (profile_dir / "plan.json").string());
  for (const auto& planned : plan.at("runs")) p.runs.push_back(read_run(profile_dir, planned));
  for (const auto& r : p.runs)
    if (r.state == "pending")
      if (auto u = read_under_way(profile_dir, r)) p.under_way.push_back(std::move(*u));
  if (const auto check = profile_dir / "packed_bed_check.json"; fs::exists(check))
    p.apriori_check = core::read_json_file(check, check.string());
  if (const auto refinement = profile_dir / "refinement.json"; fs::exists(refinement))
    p.refinement = core::read_json_file(refinement, refinement.string());
  for (const auto& r : p.runs) {
    if (r.state != "done" || !r.scene.is_object()) continue;
    p.duration = r.scene.at("time").at("duration").get<double>();
    p.statistics_window = r.scene.at("statistics").at("window").get<std::array<double, 2>>();
    break;
  }
  return p;
}

}  // namespace

std::optional<PlannedGrid> planned_grid(const json& parameters) {
  if (!parameters.is_object()) return std::nullopt;
  for (const auto& [axis, p] : parameters.items()) {
    if (!p.is_object() || !p.contains("cells") || !p.contains("cell_to_particle") || !p.contains("domain_to_cell")) continue;
    if (!p.at("cell_to_particle").is_number() || !p.at("domain_to_cell").is_number() || !p.at("cells").is_array()) continue;
    return PlannedGrid{p.at("cells").get<std::array<int, 3>>(), p.at("cell_to_particle").get<double>(),
                       p.at("domain_to_cell").get<double>()};
  }
  return std::nullopt;
}

std::size_t ProfileResults::count(const std::string& state) const {
  return static_cast<std::size_t>(std::count_if(runs.begin(), runs.end(), [&](const RunResult& r) { return r.state == state; }));
}

CampaignResults read_campaign_results(const fs::path& dir) {
  const json identity = core::read_json_file(dir / "campaign.json", (dir / "campaign.json").string());
  CampaignResults c{identity.value("name", dir.filename().string()), identity.value("description", ""),
                    identity.value("study", "generic"), dir, {}};
  std::vector<fs::path> profiles;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_directory() && fs::exists(entry.path() / "plan.json")) profiles.push_back(entry.path());
  }
  std::sort(profiles.begin(), profiles.end());
  for (const auto& p : profiles) c.profiles.push_back(read_profile(p));
  return c;
}

std::vector<CampaignResults> read_results(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw core::InputError("DIR", dir.string(), "must be a campaign results folder");
  if (fs::exists(dir / "campaign.json")) return {read_campaign_results(dir)};
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_directory() && fs::exists(entry.path() / "campaign.json")) folders.push_back(entry.path());
  }
  if (folders.empty()) {
    throw core::InputError("DIR", dir.string(), "holds no campaign results (no campaign.json in it or its subfolders)");
  }
  std::sort(folders.begin(), folders.end());
  std::vector<CampaignResults> out;
  for (const auto& f : folders) out.push_back(read_campaign_results(f));
  return out;
}

}  // namespace cfddem::results
