#pragma once
#include <nlohmann/json.hpp>

#include "studies/advise/advice_result.hpp"

namespace cfddem::advise {

// The advice as one JSON object, lengths in metres (keys listed in README "cfddem-advise").
nlohmann::json advice_json(const AdviceResult& result);

// Shared with the literature report.
nlohmann::json verdict_json(const refmap::Verdict& verdict);

}  // namespace cfddem::advise
