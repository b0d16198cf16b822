#include "solver/simulation/scene_compatibility.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace cfddem::simulation {

namespace {
// Keys a later solver added with a value other than empty: the value that runs before it had.
const std::array<std::pair<const char*, const char*>, 1> kAddedWithOldBehaviour{{{"/gas/simple/algorithm", "simple"}}};
}  // namespace

bool is_added_as_before(const nlohmann::json& op) {
  if (op.value("op", std::string()) != "add" || !op.contains("value")) return false;
  const nlohmann::json& value = op.at("value");
  if (value.empty()) return true;
  const std::string path = op.value("path", std::string());
  return std::any_of(kAddedWithOldBehaviour.begin(), kAddedWithOldBehaviour.end(),
                     [&](const auto& k) { return path == k.first && value == k.second; });
}

bool differ_only_by_keys_added_as_before(const std::string& saved, const std::string& now) {
  const auto a = nlohmann::json::parse(saved, nullptr, false), b = nlohmann::json::parse(now, nullptr, false);
  if (a.is_discarded() || b.is_discarded()) return false;
  const auto ops = nlohmann::json::diff(a, b);
  return std::all_of(ops.begin(), ops.end(), is_added_as_before);
}

}  // namespace cfddem::simulation
