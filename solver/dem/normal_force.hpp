#pragma once
// The linear spring-dashpot normal force (contact_material.hpp), the one evaluator shared by the
// contact loop and the read-only contact queries, so a probe's recomputed force matches the engine.
#include "solver/core/types.hpp"

namespace cfddem::dem {

// Signed magnitude along -n (n from i to its partner): k_n delta + gamma d(delta)/dt, with the
// overlap rate (v_i - v_j).n. No tension cut-off (the closed-form restitution holds exactly).
inline core::Real linear_normal_force(core::Real normal_stiffness, core::Real overlap, core::Real gamma,
                                      core::Real overlap_rate) {
  return normal_stiffness * overlap + gamma * overlap_rate;
}

}  // namespace cfddem::dem
