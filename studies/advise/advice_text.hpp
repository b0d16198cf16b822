#pragma once
#include <string>

#include "studies/advise/advice_result.hpp"

namespace cfddem::advise {

// The advice as a person reads it on a terminal (lengths in mm).
std::string advice_text(const AdviceResult& result);

// One line naming the criteria in use and where they come from.
std::string criteria_line(const refmap::Thresholds& thresholds, const std::string& source);

}  // namespace cfddem::advise
