#include "studies/campaign/run_reuse.hpp"

#include <cmath>
#include <functional>
#include <string_view>

#include <fmt/format.h>

#include "solver/core/atomic_output.hpp"
#include "solver/core/json_object.hpp"

namespace cfddem::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kTimeSlack = 1e-9;  // s, as adaptive_run.cpp compares durations

bool starts_with(const std::string& text, std::string_view prefix) { return text.rfind(prefix, 0) == 0; }

std::optional<json> read_if_present(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  try {
    return core::read_json_file(file, file.string());
  } catch (const std::exception&) {
    return std::nullopt;  // a donor that cannot be read is no donor
  }
}

// Whether a donor's stop on met targets is one today's rule makes too (analysis::enough_to_stop): a
// record from before the frequency's floor of segments, or one that does not say how many it read,
// may not be.
bool met_by_todays_rule(const json& donor, const AdaptiveSettings& ours) {
  for (const auto& target : ours.targets)
    for (const auto& t : donor.value("targets", json::array()))
      if (t.value("target", "") == target.key && !analysis::enough_to_stop(target, t.value("effective_samples", 0.0)))
        return false;
  return true;
}

struct Match {
  std::string why;
  bool continues = false;
};

// Why the donor's adaptive record would also be this profile's, or where this profile would go on
// from it, or nothing.
std::optional<Match> same_adaptive_outcome(const json& donor, const AdaptiveSettings& ours) {
  const auto number = [&](const char* key) { return donor.value(key, std::nan("")); };
  if (donor.value("until", json()) != ours.until) return std::nullopt;
  if (donor.value("stop_when_above", json::object()) != json(ours.stop_when_above)) return std::nullopt;
  if (donor.value("stop_when_below", json::object()) != json(ours.stop_when_below)) return std::nullopt;
  if (!(std::abs(number("step") - ours.step) <= kTimeSlack)) return std::nullopt;
  const auto& durations = donor.value("durations", json::array());
  if (durations.empty()) return std::nullopt;
  const double last = durations.back().get<double>();
  const std::string stopped = donor.value("stopped", "");
  if (starts_with(stopped, kStoppedAtMaximum) && std::abs(number("max_duration") - ours.max_duration) <= kTimeSlack)
    return Match{fmt::format("the same scene and adaptive rules, run to the same maximum of {:g} s", ours.max_duration)};
  const bool met_then = starts_with(stopped, kStoppedTargetsMet);
  const bool met_now = met_then && met_by_todays_rule(donor, ours);
  if (met_then && !met_now && last < ours.max_duration - kTimeSlack)
    return Match{fmt::format("the same scene and adaptive rules, stopped at {:g} s on a frequency read from fewer than "
                             "the {:g} segments a stop needs now: continued from there to this profile's maximum of {:g} s",
                             last, analysis::kFewestSegmentsToStop, ours.max_duration),
                 true};
  if ((met_now || starts_with(stopped, kStoppedDecided)) &&
      last <= ours.max_duration + kTimeSlack)
    return Match{fmt::format("the same scene and adaptive rules, stopped at {:g} s ({}), within this profile's "
                             "maximum of {:g} s",
                             last, stopped, ours.max_duration)};
  if (starts_with(stopped, kStoppedAtMaximum) && number("max_duration") < ours.max_duration - kTimeSlack)
    return Match{fmt::format("the same scene and adaptive rules, run to its maximum of {:g} s with targets unmet: "
                             "continued from there to this profile's maximum of {:g} s",
                             number("max_duration"), ours.max_duration),
                 true};
  return std::nullopt;
}

// Why `dir` holds the planned run's result or its beginning, or nothing.
std::optional<Match> reusable(const fs::path& dir, const PlannedRun& run, const AdaptiveSettings* adaptive) {
  const auto record = read_if_present(dir / "run.json");
  if (!record || !record->value("ok", false) || !fs::exists(dir / "summary.json")) return std::nullopt;
  const auto scene = read_if_present(dir / "scene.json");
  if (!scene || *scene != run.scene) return std::nullopt;
  const auto donor_adaptive = read_if_present(dir / "adaptive.json");
  if (!adaptive) return donor_adaptive ? std::nullopt : std::optional<Match>(Match{"the same scene"});
  auto match = donor_adaptive ? same_adaptive_outcome(*donor_adaptive, *adaptive) : std::nullopt;
  std::error_code ec;
  if (match && match->continues && !fs::is_regular_file(dir / "state.bin", ec)) return std::nullopt;  // nothing to go on from
  return match;
}

// Where a copied or continued run came from, for its run.json.
json origin_of(const ReusableRun& donor, const json& donor_record) {
  const fs::path profile = donor.dir.parent_path().parent_path();
  return {{"folder", profile.parent_path().string()},
          {"profile", profile.filename().string()},
          {"run", donor.dir.filename().string()},
          {"wall_seconds", donor_record.value("wall_seconds", 0.0)},
          {"why", donor.why}};
}

// Copies the plain files of `from` into `to` (not its folders), but those `skip` names.
void copy_plain_files(const fs::path& from, const fs::path& to, const std::function<bool(const fs::path&)>& skip) {
  for (const auto& e : fs::directory_iterator(from))
    if (e.is_regular_file() && !skip(e.path().filename()))
      fs::copy_file(e.path(), to / e.path().filename(), fs::copy_options::overwrite_existing);
}

}  // namespace

std::optional<ReusableRun> find_reusable(const PlannedRun& run, const AdaptiveSettings* adaptive,
                                         const std::vector<fs::path>& folders) {
  for (const auto& folder : folders) {
    std::error_code ec;
    for (const auto& profile : fs::directory_iterator(folder, ec)) {
      std::error_code inner;
      for (const auto& dir : fs::directory_iterator(profile.path() / "runs", inner))
        if (const auto match = reusable(dir.path(), run, adaptive))
          return ReusableRun{dir.path(), match->why, match->continues};
    }
  }
  return std::nullopt;
}

std::optional<ReusableRun> stopped_short(const fs::path& done_dir, const PlannedRun& run,
                                         const AdaptiveSettings& adaptive) {
  const auto match = reusable(done_dir, run, &adaptive);
  if (!match || !match->continues) return std::nullopt;
  return ReusableRun{done_dir, match->why, true};
}

void reopen(const ReusableRun& own, const fs::path& staging) {
  const json record = core::read_json_file(own.dir / "run.json", (own.dir / "run.json").string());
  fs::create_directories(staging.parent_path());
  fs::rename(own.dir, staging);
  // The run's record and stop are rewritten as it lands again; until then they would say it is done.
  fs::remove(staging / "run.json");
  fs::remove(staging / "adaptive.json");
  core::write_file_atomically(staging / kContinuedFromFile, origin_of(own, record).dump(2) + "\n");
}

json copy_reusable(const ReusableRun& donor, const std::string& id, const fs::path& staging) {
  copy_plain_files(donor.dir, staging, [](const fs::path& name) { return name.extension() == ".bin" || name == "run.json"; });
  json record = core::read_json_file(donor.dir / "run.json", (donor.dir / "run.json").string());
  record["reused_from"] = origin_of(donor, record);
  record["id"] = id;
  record["wall_seconds"] = 0.0;  // this campaign spent nothing on it
  return record;
}

void stage_continuation(const ReusableRun& donor, const fs::path& staging) {
  copy_plain_files(donor.dir, staging, [](const fs::path& name) {
    return name == "checkpoint.bin" || name == "run.json" || name == "adaptive.json";
  });
  const json record = core::read_json_file(donor.dir / "run.json", (donor.dir / "run.json").string());
  core::write_file_atomically(staging / kContinuedFromFile, origin_of(donor, record).dump(2) + "\n");
}

}  // namespace cfddem::campaign
