#pragma once
#include <nlohmann/json.hpp>

#include "studies/advise/advice_result.hpp"

namespace cfddem::advise {

// The advice as one JSON object, lengths in metres (keys listed in README "cfddem-advise").
nlohmann::json advice_json(const AdviceResult& result);

// Shared pieces, also used for the literature report.
nlohmann::json verdict_json(const refmap::Verdict& verdict);
nlohmann::json thresholds_json(const refmap::Thresholds& thresholds);

}  // namespace cfddem::advise
