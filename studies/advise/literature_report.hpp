#pragma once
// The literature cases on the reference map: text for a terminal, JSON for scripts.
#include <string>

#include <nlohmann/json.hpp>

#include "literature/table4_loader.hpp"
#include "studies/refmap/literature_check.hpp"

namespace cfddem::advise {

inline constexpr double kSeedPercentInside = 80.9;  // seed, text under Fig. 12

std::string literature_text(const literature::LiteratureTable& table, const refmap::LiteratureCheck& check,
                            const refmap::Thresholds& thresholds, const std::string& thresholds_source);
nlohmann::json literature_json(const literature::LiteratureTable& table, const refmap::LiteratureCheck& check,
                               const refmap::Thresholds& thresholds, const std::string& thresholds_source);

}  // namespace cfddem::advise
