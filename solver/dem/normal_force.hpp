#pragma once
// The linear spring-dashpot normal force (contact_material.hpp), the one evaluator shared by the
// contact loop and the read-only contact queries, so a probe's recomputed force matches the engine.
#include <algorithm>

#include "solver/core/types.hpp"

namespace cfddem::dem {

// Compressive magnitude along -n (n from i to its partner): max(0, k_n delta + gamma d(delta)/dt),
// with the overlap rate (v_i - v_j).n. Near the end of a damped contact the dashpot would pull the
// spheres together; the force is cut at zero instead, as LIGGGHTS' hooke model with limitForce and
// LAMMPS' granular limit_damping do, so contacts never attract and the friction and rolling limits
// (mu F_n) vanish with the force. The rebound is then slightly more elastic than the nominal e
// (clipped_restitution in contact_material.hpp: 0.902 for e = 0.9).
inline core::Real linear_normal_force(core::Real normal_stiffness, core::Real overlap, core::Real gamma,
                                      core::Real overlap_rate) {
  return std::max(core::Real{0}, normal_stiffness * overlap + gamma * overlap_rate);
}

}  // namespace cfddem::dem
