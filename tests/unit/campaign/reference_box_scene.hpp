#pragma once
// The keys a campaign relies on, with the reference bed's box and particle
// (solver/scenes/reference_bed_0.9.json): enough to plan grids without a whole scene.
#include <nlohmann/json.hpp>

namespace cfddem::test {

inline const nlohmann::json kReferenceBoxScene = nlohmann::json::parse(R"({
  "domain": {"size": [0.09, 0.008, 0.5]}, "particles": {"diameter": 0.001545},
  "grid": {"cells": [25, 2, 139]}, "time": {"duration": 10}, "statistics": {"window": [5, 10]},
  "void_fraction": {"method": "exact"}})");

}  // namespace cfddem::test
