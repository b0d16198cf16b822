#pragma once
// The structured grid nearest to a target size ratio for a scene's domain and particles.
#include <array>
#include <string>

#include <nlohmann/json.hpp>

#include "studies/campaign/campaign_spec.hpp"

namespace cfddem::campaign {

struct GridChoice {
  std::array<int, 3> cells;
  double cell_to_particle;  // realised S_c/d_p
  double domain_to_cell;    // realised S_d/S_c
};

// One measure for every grid of the sweep (solver/core/size_measure.hpp): area based when the base
// scene's grid has one cell in depth (n_y = 1, which is kept), volume based otherwise, also for a
// chosen grid one cell deep, as the seed measured its sweeps of the reference bed. n_y is the floor or ceiling of
// l_y / S; n_x and n_z the floor or ceiling of l_i / S', where S' makes the cell volume
// S^3 for that n_y; whichever combination comes nearest the target.
// Throws core::InputError(field, ...) when the nearest grid misses by more than 10 %.
GridChoice grid_for_target(const nlohmann::json& scene, AxisKind kind, double target, const std::string& field);

}  // namespace cfddem::campaign
