#pragma once
// Read-only questions about one particle's contacts, answered by brute force over all particles and
// the walls from the engine's current positions and velocities (for probes: O(N) per call, nothing
// cached, nothing written). The normal forces use the engine's own evaluator (normal_force.hpp) and
// dashpots (contact_material.hpp), so they match what the contact loop computes for the same state.
#include <vector>

#include "solver/dem/dem_engine.hpp"

namespace cfddem::dem {

struct NormalContact {
  int partner;          // particle index, or -1 - (2 axis + upper) for a wall face
  Vec3 normal;          // unit, from the particle to its partner
  Real force;           // k_n delta + gamma d(delta)/dt; the force on the particle is -force * normal
  Vec3 relative_spin;   // omega_i - omega_j (omega_i on a wall), as the rolling model reads it; 0 without rotation
};

// Every touching partner of particle i (an index into engine.particles()).
std::vector<NormalContact> contact_normal_forces(const Engine& engine, int i);

// Eq. B1 with mu_r = 1: -sum_j |F_n,ij| r_i omega_ij / |omega_ij| (N m), through the engine's own
// rolling model; the rolling-resistance torque for any mu_r is mu_r times this.
Vec3 rolling_torque_per_coefficient(const std::vector<NormalContact>& contacts, Real radius);

// The index of the particle with the given id (the engine reorders particles), or -1.
int index_of_id(const Particles& particles, int id);

}  // namespace cfddem::dem
