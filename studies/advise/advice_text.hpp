#pragma once
#include <string>

#include "studies/advise/advice_result.hpp"

namespace cfddem::advise {

// The advice as a person reads it on a terminal (lengths in mm).
std::string advice_text(const AdviceResult& result);

}  // namespace cfddem::advise
