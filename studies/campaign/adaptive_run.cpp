#include "studies/campaign/adaptive_run.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string_view>

#include <fmt/format.h>

#include "solver/core/atomic_output.hpp"
#include "solver/core/json_object.hpp"
#include "studies/analysis/series_analysis.hpp"

namespace cfddem::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A duration reached within a hundredth of a fluid step counts as reached.
constexpr double kTimeSlack = 1e-9;

struct RunEnd {
  double duration;
  double window_begin;
};

// The scene's nominal end and window (the summary's simulated_seconds is a sum of time steps).
RunEnd end_of(const fs::path& dir) {
  const json scene = core::read_json_file(dir / "resolved_scene.json", "resolved_scene.json");
  return {scene.at("time").at("duration").get<double>(), scene.at("statistics").at("window").at(0).get<double>()};
}

std::vector<analysis::TargetReading> readings_of(const fs::path& dir, const AdaptiveSettings& s, const RunEnd& end) {
  analysis::AnalyzeRequest request;
  std::set<std::string> columns;
  for (const auto& t : s.targets) columns.insert(t.column);
  request.columns.assign(columns.begin(), columns.end());
  request.window = std::pair{end.window_begin, end.duration};
  try {
    return analysis::read_targets(analysis::analyze_series(dir / "series.csv", request), s.targets);
  } catch (const core::InputError&) {
    // A target's column the series lacks: read the others, that one stays unmet.
    std::vector<analysis::TargetReading> readings;
    for (const auto& t : s.targets) {
      analysis::AnalyzeRequest one = request;
      one.columns = {t.column};
      try {
        readings.push_back(analysis::read_targets(analysis::analyze_series(dir / "series.csv", one), {t}).front());
      } catch (const core::InputError&) {
        readings.push_back({t});
      }
    }
    return readings;
  }
}

// The first stop_when_below target whose 95 % interval lies below its value, as words.
std::optional<std::string> decided_below(const std::vector<analysis::TargetReading>& readings, const AdaptiveSettings& s) {
  for (const auto& r : readings) {
    const auto limit = s.stop_when_below.find(r.target.key);
    if (limit == s.stop_when_below.end() || !r.available || !(r.value + r.half_width < limit->second)) continue;
    return fmt::format("{}: the 95 % interval of {}, {:.4g} +- {:.2g}, lies below {:g}", kStoppedDecided, r.target.key,
                       r.value, r.half_width, limit->second);
  }
  return std::nullopt;
}

// The first stop_when_above column whose window maximum (summary.json) exceeds its value, as words.
std::optional<std::string> decided(const fs::path& dir, const AdaptiveSettings& s) {
  if (s.stop_when_above.empty()) return std::nullopt;
  const json summary = core::read_json_file(dir / "summary.json", "summary.json");
  const json& stats = summary.at("statistics");
  for (const auto& [column, limit] : s.stop_when_above) {
    if (!stats.contains(column)) continue;
    const double max = stats.at(column).at("max").get<double>();
    if (max > limit)
      return fmt::format("{}: the window's maximum of {}, {:.4g}, exceeds {:g} and cannot fall", kStoppedDecided, column, max,
                         limit);
  }
  return std::nullopt;
}

// What a run in progress has read so far (kAdaptiveProgressFile).
void write_progress(const fs::path& dir, const AdaptiveResult& r, const AdaptiveSettings& s, const RunEnd& end) {
  json progress = to_json(r, s);
  progress.erase("stopped");
  progress["window"] = {end.window_begin, end.duration};
  // The run's end at which each target would be met by the square-root rule, and the run's.
  double projected = end.duration;
  for (std::size_t i = 0; i < r.readings.size(); ++i) {
    const double needs = end.window_begin + analysis::window_needed(r.readings[i], end.duration - end.window_begin);
    progress["targets"][i]["needs_duration"] = std::isfinite(needs) ? json(needs) : json(nullptr);
    projected = std::max(projected, needs);
  }
  progress["projected_duration"] = std::min(projected, s.max_duration);
  progress["projection_capped"] = projected > s.max_duration;
  core::write_file_atomically(dir / kAdaptiveProgressFile, progress.dump(2) + "\n");
}

AdaptiveResult continue_from(const fs::path& dir, const AdaptiveSettings& s, double first_duration,
                             const std::function<int(double)>& extend) {
  AdaptiveResult r;
  // The ends passed before a kill follow from the rule below: the first segment's, then one step each.
  const double resumed_at = end_of(dir).duration;
  for (double t = first_duration; t < resumed_at - kTimeSlack && t < s.max_duration - kTimeSlack;
       t = std::min(t + s.step, s.max_duration))
    r.durations.push_back(t);
  if (!fs::exists(dir / "summary.json")) {
    const double killed_at = core::read_json_file(dir / "resolved_scene.json", "resolved_scene.json")
                                 .at("time")
                                 .at("duration")
                                 .get<double>();
    if (extend(killed_at) != 0 || !fs::exists(dir / "summary.json")) {
      r.stopped = fmt::format("the extension to {:g} s failed", killed_at);
      return r;
    }
  }
  for (;;) {
    const RunEnd end = end_of(dir);
    r.durations.push_back(end.duration);
    r.readings = readings_of(dir, s, end);
    r.ok = true;
    write_progress(dir, r, s, end);
    if (analysis::all_met(r.readings)) {
      r.stopped = kStoppedTargetsMet;
      return r;
    }
    if (const auto why = decided(dir, s)) {
      r.stopped = *why;
      return r;
    }
    if (const auto why = decided_below(r.readings, s)) {
      r.stopped = *why;
      return r;
    }
    if (end.duration >= s.max_duration - kTimeSlack) {
      r.stopped = fmt::format("{} {:g} s reached with targets unmet", kStoppedAtMaximum, s.max_duration);
      return r;
    }
    const double next = std::min(end.duration + s.step, s.max_duration);
    if (extend(next) != 0 || !fs::exists(dir / "summary.json")) {
      r.ok = false;
      r.stopped = fmt::format("the extension from {:g} s to {:g} s failed", end.duration, next);
      return r;
    }
  }
}

}  // namespace

AdaptiveResult continue_until_precise(const fs::path& dir, const AdaptiveSettings& s, double first_duration,
                                      const std::function<int(double)>& extend) {
  AdaptiveResult r = continue_from(dir, s, first_duration, extend);
  std::error_code ec;
  fs::remove(dir / kAdaptiveProgressFile, ec);
  return r;
}

json settings_json(const AdaptiveSettings& s) {
  json out{{"until", s.until}, {"max_duration", s.max_duration}, {"step", s.step}, {"stop_when_above", s.stop_when_above}};
  if (!s.stop_when_below.empty()) out["stop_when_below"] = s.stop_when_below;
  return out;
}

AdaptiveSettings settings_from_json(const json& value, const std::string& field) {
  core::JsonObject o(value, field);
  AdaptiveSettings s;
  s.until = o.required("until");
  s.targets = analysis::parse_precision_targets(s.until, o.path_of("until"));
  s.max_duration = o.positive("max_duration");
  s.step = o.positive("step");
  read_stop_limits(o, s, /*allow_empty=*/true);
  o.finish();
  return s;
}

void read_stop_limits(core::JsonObject& o, AdaptiveSettings& s, bool allow_empty) {
  for (const char* key : {"stop_when_above", "stop_when_below"}) {
    if (!o.has(key)) continue;
    const bool below = std::string_view(key) == "stop_when_below";
    const json& stops = o.required(key);
    if (!stops.is_object() || (stops.empty() && !allow_empty))
      throw core::InputError(o.path_of(key), stops.dump(),
                             below ? "must be an object of TARGET: value, a target of \"until\", such as "
                                     "{\"pressure_z45mm.sd\": 1.0}"
                                   : "must be an object of COLUMN: value, such as {\"psi_m\": 0.01}");
    for (const auto& [name, value] : stops.items()) {
      const std::string path = o.path_of(key) + "." + name;
      const double limit = value.is_number() ? value.get<double>() : std::nan("");
      if (!below) {
        if (!std::isfinite(limit)) throw core::InputError(path, value.dump(), "must be a finite number");
        s.stop_when_above[name] = limit;
        continue;
      }
      const std::string target = name;  // a structured binding cannot be captured in C++17 (clang refuses)
      if (std::none_of(s.targets.begin(), s.targets.end(), [&](const auto& t) { return t.key == target; }))
        throw core::InputError(path, value.dump(), "must name a target of \"until\"");
      if (!(limit > 0) || !std::isfinite(limit)) throw core::InputError(path, value.dump(), "must be a positive finite number");
      s.stop_when_below[name] = limit;
    }
  }
}

json to_json(const AdaptiveResult& r, const AdaptiveSettings& s) {
  return {{"until", s.until},
          {"max_duration", s.max_duration},
          {"step", s.step},
          {"stop_when_above", s.stop_when_above},
          {"stop_when_below", s.stop_when_below},
          {"durations", r.durations},
          {"targets", analysis::to_json(r.readings)},
          {"stopped", r.stopped}};
}

}  // namespace cfddem::campaign
