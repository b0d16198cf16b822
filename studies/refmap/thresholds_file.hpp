#pragma once
// Criteria read from a file instead of the seed's: what a campaign measured (its critical
// ratios with half-interval uncertainties), in the JSON that `cfddem-advise --json` prints
// under "thresholds":
//   {"pcm_cell_to_particle": {"value": 3.82, "band": 0.02},
//    "domain_to_cell":       {"value": 19.3, "band": 0.92},
//    "min_cell_to_particle": {"value": 1.63, "band": 0.07}}
#include <filesystem>
#include <string_view>

#include <nlohmann/json.hpp>

#include "studies/refmap/criteria.hpp"

namespace cfddem::refmap {

// Throws core::InputError naming the key path for a missing, unknown or impossible value.
Thresholds thresholds_from_json(const nlohmann::json& value, std::string_view source);
Thresholds read_thresholds_file(const std::filesystem::path& path, std::string_view field);
nlohmann::json thresholds_to_json(const Thresholds& thresholds);

}  // namespace cfddem::refmap
