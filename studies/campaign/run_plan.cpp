#include "studies/campaign/run_plan.hpp"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <map>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "studies/campaign/grid_target.hpp"
#include "studies/campaign/scene_paths.hpp"

namespace cfddem::campaign {

using core::InputError;
using nlohmann::json;

namespace {

// An object value (several scene keys swept together) reads as its values in key order, an
// array as its items joined by x (cells 9x1x50).
std::string slug(const json& v) {
  if (v.is_object() || v.is_array()) {
    std::string joined;
    for (const auto& item : v) joined += (joined.empty() ? "" : v.is_array() ? "x" : "_") + slug(item);
    return joined.substr(0, 24);
  }
  const std::string text = v.is_number() ? fmt::format("{:g}", v.get<double>())
                           : v.is_string() ? v.get<std::string>()
                           : v.is_null()   ? std::string("none")
                                           : v.dump();
  std::string out;
  for (const char c : text) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' ? c : '_';
  return out.substr(0, 24);
}

void set_existing(json& scene, const std::string& pointer, const json& value, const std::string& field) {
  const json::json_pointer p(pointer);
  if (!scene.contains(p)) throw InputError(field, pointer, "does not exist in the base scene");
  scene[p] = value;
}

// Every leaf of a merge patch must name a value the base scene has (no typos slip in).
void check_patch(const json& scene, const json& patch, const std::string& field) {
  const json leaves = patch.flatten();
  for (const auto& [pointer, value] : leaves.items()) {
    if (!scene.contains(json::json_pointer(pointer))) throw InputError(field, pointer, "does not exist in the base scene");
  }
}

void apply(const Axis& axis, const json& value, std::size_t axis_index, json& scene, json& parameters) {
  const std::string field = fmt::format("campaign.axes[{}]", axis_index);
  if (axis.kind == AxisKind::scene_patch) {
    check_patch(scene, value, field + ".patches");
    scene.merge_patch(value);
    parameters[axis.name] = value;
    return;
  }
  if (axis.kind == AxisKind::scene_path) {
    set_existing(scene, axis.path, value, field + ".path");
    parameters[axis.name] = value;
    return;
  }
  const auto g = grid_for_target(scene, axis.kind, value.get<double>(),
                                 field + (axis.kind == AxisKind::cell_to_particle ? ".cell_to_particle" : ".domain_to_cell"));
  scene[json::json_pointer(scene_paths::kGridCells)] = g.cells;
  parameters[axis.name] = {{"target", value}, {"cells", g.cells}, {"cell_to_particle", g.cell_to_particle},
                           {"domain_to_cell", g.domain_to_cell}};
}

const char* values_key(AxisKind kind) {
  switch (kind) {
    case AxisKind::scene_path: return "values";
    case AxisKind::cell_to_particle: return "cell_to_particle";
    case AxisKind::domain_to_cell: return "domain_to_cell";
    case AxisKind::scene_patch: return "patches";
  }
  return "values";
}

// Two runs of one scene are one run twice (two grid targets that pick the same grid, a value given
// twice): refused, naming the first axis where their parameters differ, or the value repeated.
void check_distinct(const CampaignSpec& c, const std::vector<PlannedRun>& runs) {
  std::map<std::string, std::size_t> seen;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const auto [it, fresh] = seen.emplace(runs[r].scene.dump(), r);
    if (fresh) continue;
    const PlannedRun& first = runs[it->second];
    std::size_t a = 0;
    while (a + 1 < c.axes.size() && first.parameters.at(c.axes[a].name) == runs[r].parameters.at(c.axes[a].name)) ++a;
    const json& mine = runs[r].parameters.at(c.axes[a].name);
    const json& theirs = first.parameters.at(c.axes[a].name);
    const auto shown = [](const json& v) { return v.is_object() && v.contains("target") ? v.at("target").dump() : v.dump(); };
    throw InputError(fmt::format("campaign.axes[{}].{}", a, values_key(c.axes[a].kind)), shown(mine),
                     mine == theirs ? "is given twice: duplicate runs"
                                    : fmt::format("gives the same scene as {} (run {}): duplicate runs", shown(theirs), first.id));
  }
}

}  // namespace

std::string stable_hash(const json& value) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : value.dump()) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

std::vector<PlannedRun> plan_runs(const CampaignSpec& c, const std::string& profile_name) {
  const auto it = c.profiles.find(profile_name);
  if (it == c.profiles.end()) throw InputError("--profile", profile_name, "is not a profile of this campaign");
  const Profile& profile = it->second;
  std::vector<const std::vector<json>*> values;
  for (const auto& axis : c.axes) {
    const auto own = profile.axis_values.find(axis.name);
    values.push_back(own == profile.axis_values.end() ? &axis.values : &own->second);
  }
  std::vector<std::size_t> index(c.axes.size(), 0);
  std::vector<PlannedRun> runs;
  for (;;) {
    json scene = c.base_scene;
    for (const auto& [pointer, value] : profile.scene.items()) scene[json::json_pointer(pointer)] = value;
    json parameters = json::object();
    std::string name;
    for (std::size_t a = 0; a < c.axes.size(); ++a) {
      const json& v = (*values[a])[index[a]];
      apply(c.axes[a], v, a, scene, parameters);
      name += (a ? "_" : "") + c.axes[a].name + "-" + slug(v);
    }
    set_existing(scene, scene_paths::kDuration, profile.duration, "campaign base_scene");
    set_existing(scene, scene_paths::kStatisticsWindow, {profile.statistics_begin, profile.statistics_end},
                 "campaign base_scene");
    // The profile's settings are part of a run's identity: a profile edited to simulate longer
    // must not pass off the shorter runs already in the folder as its own.
    json settings{{"duration", profile.duration},
                  {"statistics", {profile.statistics_begin, profile.statistics_end}},
                  {"scene", profile.scene}};
    if (profile.adaptive) {
      settings["until"] = profile.adaptive->until;
      settings["max_duration"] = profile.adaptive->max_duration;
      settings["step"] = profile.adaptive->step;
      if (!profile.adaptive->stop_when_above.empty()) settings["stop_when_above"] = profile.adaptive->stop_when_above;
      if (!profile.adaptive->stop_when_below.empty()) settings["stop_when_below"] = profile.adaptive->stop_when_below;
    }
    const json key{{"campaign", c.name}, {"profile", profile_name}, {"parameters", parameters}, {"settings", settings}};
    runs.push_back({name + "-" + stable_hash(key).substr(0, 8), parameters, scene});
    std::size_t a = c.axes.size();
    while (a > 0 && ++index[a - 1] == values[a - 1]->size()) index[--a] = 0;
    if (a == 0) break;
  }
  check_distinct(c, runs);
  return runs;
}

}  // namespace cfddem::campaign
