#include "studies/campaign/campaign_spec.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "solver/core/json_object.hpp"

namespace cfddem::campaign {

using core::InputError;
using nlohmann::json;

namespace {

// Positive ratios for grid targets, any non-empty array otherwise (campaign.axes[i].values ...).
void check_values(const Axis& axis, const json& values, const std::string& field) {
  if (!values.is_array() || values.empty()) throw InputError(field, values.dump(), "must be a non-empty array");
  if (axis.kind == AxisKind::scene_path) return;
  if (axis.kind == AxisKind::scene_patch) {
    for (const auto& v : values) {
      if (!v.is_object() || v.empty()) throw InputError(field, v.dump(), "must hold non-empty objects (merge patches)");
    }
    return;
  }
  for (const auto& v : values) {
    if (!v.is_number() || !(v.get<double>() > 0.0)) throw InputError(field, v.dump(), "must hold positive ratios");
  }
}

Axis parse_axis(core::JsonObject& o) {
  Axis a{o.label("name"), AxisKind::scene_path, "", {}};
  const char* keys[] = {"values", "cell_to_particle", "domain_to_cell", "patches"};
  int given = 0;
  for (const char* k : keys) given += o.has(k);
  if (given != 1) {
    throw InputError(o.path(), a.name, "needs exactly one of values (with path), cell_to_particle, domain_to_cell, patches");
  }
  const json* values = nullptr;
  std::string key = "values";
  if (o.has("values")) {
    a.path = o.text("path");
    values = &o.required("values");
    try {
      (void)json::json_pointer(a.path);
    } catch (const json::exception&) {
      throw InputError(o.path_of("path"), a.path, "must be a JSON pointer such as /gas/inlet_velocity");
    }
    if (a.path.empty())  // the pointer "" is the whole scene, which an axis would replace
      throw InputError(o.path_of("path"), a.path, "must point into the scene, such as /gas/inlet_velocity ('' is the whole scene)");
  } else if (o.has("patches")) {
    a.kind = AxisKind::scene_patch;
    key = "patches";
    values = &o.required(key);
  } else {
    a.kind = o.has("cell_to_particle") ? AxisKind::cell_to_particle : AxisKind::domain_to_cell;
    key = a.kind == AxisKind::cell_to_particle ? "cell_to_particle" : "domain_to_cell";
    values = &o.required(key);
  }
  check_values(a, *values, o.path_of(key));
  a.values.assign(values->begin(), values->end());
  o.finish();
  return a;
}

void parse_profile_axes(core::JsonObject& o, const std::vector<Axis>& axes, Profile& p) {
  auto given = o.optional_object("axes");
  if (!given) return;
  for (const auto& item : o.required("axes").items()) {
    const std::string& name = item.key();
    const json& values = item.value();
    const auto axis = std::find_if(axes.begin(), axes.end(), [&](const Axis& a) { return a.name == name; });
    if (axis == axes.end()) throw InputError(given->path_of(name), name, "is not an axis of this campaign");
    check_values(*axis, values, given->path_of(name));
    (void)given->required(name);
    p.axis_values[name].assign(values.begin(), values.end());
  }
  given->finish();
}

void parse_profile_scene(core::JsonObject& o, const json& base_scene, Profile& p) {
  auto given = o.optional_object("scene");
  if (!given) return;
  for (const auto& [pointer, value] : o.required("scene").items()) {
    json::json_pointer ptr;
    try {
      ptr = json::json_pointer(pointer);
    } catch (const json::exception&) {
      throw InputError(given->path(), pointer, "keys must be JSON pointers such as /output/vtk_every");
    }
    if (pointer.empty())
      throw InputError(given->path(), pointer, "keys must point into the scene, such as /output/vtk_every ('' is the whole scene)");
    if (!base_scene.contains(ptr)) throw InputError(given->path(), pointer, "does not exist in the base scene");
    (void)given->required(pointer);
    p.scene[pointer] = value;
  }
  given->finish();
}

void parse_adaptive(core::JsonObject& o, Profile& p) {
  if (!o.has("until")) {
    for (const char* key : {"max_duration", "step", "stop_when_above", "stop_when_below"})
      if (o.has(key)) throw InputError(o.path_of(key), o.required(key).dump(), "belongs to an adaptive profile: add \"until\"");
    return;
  }
  AdaptiveSettings a;
  a.until = o.required("until");
  a.targets = analysis::parse_precision_targets(a.until, o.path_of("until"));
  a.max_duration = o.positive("max_duration");
  a.step = o.positive("step");
  read_stop_limits(o, a, /*allow_empty=*/false);
  if (!(a.max_duration > p.duration))
    throw InputError(o.path_of("max_duration"), fmt::format("{:g}", a.max_duration),
                     fmt::format("must exceed the profile's duration ({:g} s)", p.duration));
  if (p.statistics_end != p.duration)
    throw InputError(o.path_of("statistics"), fmt::format("[{:g}, {:g}]", p.statistics_begin, p.statistics_end),
                     fmt::format("must end at the duration ({:g} s) in an adaptive profile: the window grows with the run",
                                 p.duration));
  p.adaptive = std::make_shared<const AdaptiveSettings>(std::move(a));
}

void parse_refine(core::JsonObject& o, const CampaignSpec& c, Profile& p) {
  auto given = o.optional_object("refine");
  if (!given) return;
  const auto study = kRefinableStudies.find(c.study);
  if (study == kRefinableStudies.end())
    throw InputError(o.path_of("refine"), c.study,
                     "refines the sweep of a pcm_critical, domain_resolution or lower_limit study only (campaign.study)");
  RefineSettings r{given->label("axis"), given->positive("half_width"), 4};
  if (given->has("max_added")) {
    const double n = given->positive("max_added");
    if (n != std::floor(n)) throw InputError(given->path_of("max_added"), fmt::format("{:g}", n), "must be a whole number");
    r.max_added = static_cast<std::size_t>(n);
  }
  const auto axis = std::find_if(c.axes.begin(), c.axes.end(), [&](const Axis& a) { return a.name == r.axis; });
  if (axis == c.axes.end()) throw InputError(given->path_of("axis"), r.axis, "is not an axis of this campaign");
  if (axis->kind != study->second)
    throw InputError(given->path_of("axis"), r.axis,
                     fmt::format("must be a {} axis: a {} study's criterion is a critical {}",
                                 study->second == AxisKind::cell_to_particle ? "cell_to_particle" : "domain_to_cell",
                                 c.study, study->second == AxisKind::cell_to_particle ? "S_c/d_p" : "S_d/S_c"));
  given->finish();
  p.refine = r;
}

Profile parse_profile(core::JsonObject& o, const CampaignSpec& c) {
  Profile p{o.positive("duration"), 0, 0, {}, json::object(), nullptr, std::nullopt};
  const auto w = o.numbers("statistics", 2);
  p.statistics_begin = w[0];
  p.statistics_end = w[1];
  if (!(w[0] >= 0.0 && w[0] < w[1] && w[1] <= p.duration)) {
    throw InputError(o.path_of("statistics"), fmt::format("[{}, {}]", w[0], w[1]),
                     fmt::format("must be a window 0 <= begin < end <= duration ({})", p.duration));
  }
  parse_profile_axes(o, c.axes, p);
  parse_profile_scene(o, c.base_scene, p);
  parse_adaptive(o, p);
  parse_refine(o, c, p);
  o.finish();
  return p;
}

// The runs' scenes are written elsewhere: a settled bed named relative to the base scene
// must keep pointing at the same file.
void anchor_bed_file(json& scene, const std::filesystem::path& scene_file) {
  const json::json_pointer ptr("/particles/initial/bed_file");
  if (!scene.contains(ptr) || !scene[ptr].is_string()) return;
  const std::filesystem::path bed = scene[ptr].get<std::string>();
  if (bed.is_relative()) scene[ptr] = std::filesystem::absolute(scene_file.parent_path() / bed).lexically_normal().string();
}

}  // namespace

CampaignSpec parse_campaign(const json& value, const std::filesystem::path& source) {
  core::JsonObject o(value, "campaign");
  CampaignSpec c{o.label("name"), o.text("description", ""), o.choice("study", kStudyKinds, "generic"), source, {}, {},
                 {}, {}};
  const auto scene = o.text("base_scene");
  c.base_scene_path = source.parent_path() / scene;
  c.base_scene = core::read_json_file(c.base_scene_path, "campaign.base_scene");
  anchor_bed_file(c.base_scene, c.base_scene_path);
  const json& axes = o.required("axes");
  if (!axes.is_array() || axes.empty()) throw InputError("campaign.axes", axes.dump(), "must be a non-empty array");
  for (std::size_t i = 0; i < axes.size(); ++i) {
    core::JsonObject a(axes[i], fmt::format("campaign.axes[{}]", i));
    c.axes.push_back(parse_axis(a));
    for (std::size_t j = 0; j + 1 < c.axes.size(); ++j) {
      if (c.axes[j].name == c.axes.back().name) throw InputError(a.path_of("name"), c.axes.back().name, "repeats an axis name");
    }
  }
  auto profiles = o.object("profiles");
  for (const auto& [name, value_] : value.at("profiles").items()) {
    auto p = profiles.object(name);
    c.profiles.emplace(name, parse_profile(p, c));
  }
  if (c.profiles.empty()) throw InputError("campaign.profiles", "{}", "needs at least one profile (quick, full)");
  o.finish();
  return c;
}

CampaignSpec read_campaign_file(const std::filesystem::path& path) {
  return parse_campaign(core::read_json_file(path, "CAMPAIGN"), path);
}

}  // namespace cfddem::campaign
