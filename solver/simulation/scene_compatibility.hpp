#pragma once
// Whether a checkpoint or state saved by an earlier solver belongs to the run its scene now describes:
// the resolved scene gains keys as the solver grows, and a saved scene without them must still match
// when the key's value does what every run before it did.
#include <string>

#include <nlohmann/json.hpp>

namespace cfddem::simulation {

// One operation of nlohmann::json::diff(saved, now) that is no difference: an added key that is empty
// (probes.planes: [], the run had none either) or holds what runs without it did (the SIMPLE algorithm).
bool is_added_as_before(const nlohmann::json& operation);

// The two resolved scenes (JSON text) differ only by such keys; false for text that is not JSON.
bool differ_only_by_keys_added_as_before(const std::string& saved, const std::string& now);

}  // namespace cfddem::simulation
