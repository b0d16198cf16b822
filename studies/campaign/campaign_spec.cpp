#include "studies/campaign/campaign_spec.hpp"

#include <fmt/format.h>

#include "solver/core/json_object.hpp"

namespace cfddem::campaign {

using core::InputError;
using nlohmann::json;

namespace {

Axis parse_axis(core::JsonObject& o) {
  Axis a{o.text("name"), AxisKind::scene_path, "", {}};
  const char* keys[] = {"values", "cell_to_particle", "domain_to_cell"};
  int given = 0;
  for (const char* k : keys) given += o.has(k);
  if (given != 1) {
    throw InputError(o.path(), a.name, "needs exactly one of values (with path), cell_to_particle, domain_to_cell");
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
  } else {
    a.kind = o.has("cell_to_particle") ? AxisKind::cell_to_particle : AxisKind::domain_to_cell;
    key = a.kind == AxisKind::cell_to_particle ? "cell_to_particle" : "domain_to_cell";
    values = &o.required(key);
    if (values->is_array()) {
      for (const auto& v : *values) {
        if (!v.is_number() || !(v.get<double>() > 0.0)) throw InputError(o.path_of(key), v.dump(), "must hold positive ratios");
      }
    }
  }
  if (!values->is_array() || values->empty()) {
    throw InputError(o.path_of(key), values->dump(), "must be a non-empty array");
  }
  a.values.assign(values->begin(), values->end());
  o.finish();
  return a;
}

Profile parse_profile(core::JsonObject& o) {
  Profile p{o.positive("duration"), 0, 0};
  const auto w = o.numbers("statistics", 2);
  p.statistics_begin = w[0];
  p.statistics_end = w[1];
  if (!(w[0] >= 0.0 && w[0] < w[1] && w[1] <= p.duration)) {
    throw InputError(o.path_of("statistics"), fmt::format("[{}, {}]", w[0], w[1]),
                     fmt::format("must be a window 0 <= begin < end <= duration ({})", p.duration));
  }
  o.finish();
  return p;
}

}  // namespace

CampaignSpec parse_campaign(const json& value, const std::filesystem::path& source) {
  core::JsonObject o(value, "campaign");
  CampaignSpec c{o.text("name"), source, {}, {}, {}, {}};
  const auto scene = o.text("base_scene");
  c.base_scene_path = source.parent_path() / scene;
  c.base_scene = core::read_json_file(c.base_scene_path, "campaign.base_scene");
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
    c.profiles.emplace(name, parse_profile(p));
  }
  if (c.profiles.empty()) throw InputError("campaign.profiles", "{}", "needs at least one profile (quick, full)");
  o.finish();
  return c;
}

CampaignSpec read_campaign_file(const std::filesystem::path& path) {
  return parse_campaign(core::read_json_file(path, "CAMPAIGN"), path);
}

}  // namespace cfddem::campaign
