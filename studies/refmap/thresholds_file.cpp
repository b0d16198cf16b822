#include "studies/refmap/thresholds_file.hpp"

#include <fmt/format.h>

#include "solver/core/json_object.hpp"

namespace cfddem::refmap {

namespace {

Criterion criterion(core::JsonObject& parent, std::string_view key) {
  auto o = parent.object(key);
  const double value = o.positive("value");
  const double band = o.in_range("band", 0.0, value);
  o.finish();
  return {value, band};
}

}  // namespace

Thresholds thresholds_from_json(const nlohmann::json& value, std::string_view source) {
  core::JsonObject o(value, std::string(source));
  Thresholds t{criterion(o, "pcm_cell_to_particle"), criterion(o, "domain_to_cell"),
               criterion(o, "min_cell_to_particle")};
  o.finish();
  if (!(t.lower.value < t.pcm.value)) {
    throw core::InputError(o.path_of("min_cell_to_particle.value"), fmt::format("{}", t.lower.value),
                           fmt::format("must be below pcm_cell_to_particle.value ({})", t.pcm.value));
  }
  return t;
}

Thresholds read_thresholds_file(const std::filesystem::path& path, std::string_view field) {
  return thresholds_from_json(core::read_json_file(path, field), path.string());
}

nlohmann::json thresholds_to_json(const Thresholds& t) {
  const auto c = [](const Criterion& k) { return nlohmann::json{{"value", k.value}, {"band", k.band}}; };
  return {{"pcm_cell_to_particle", c(t.pcm)},
          {"domain_to_cell", c(t.domain_resolution)},
          {"min_cell_to_particle", c(t.lower)}};
}

}  // namespace cfddem::refmap
