#pragma once
// Small scenes for the contact verification: a large empty box, no gravity, steps of a chosen
// fraction of the collision time, and helpers to run until a contact is over.
#include <omp.h>

#include "solver/dem/contact_material.hpp"
#include "solver/dem/dem_engine.hpp"

namespace cfddem::dem::testing {

inline constexpr double kRadius = 0.5 * 1.545e-3;
inline constexpr double kDensity = 1150.0;
inline constexpr double kPi = 3.14159265358979323846;
inline double sphere_mass() { return kDensity * 4.0 / 3.0 * kPi * kRadius * kRadius * kRadius; }

inline DemSettings free_space(double restitution, TangentialModel tangential, double friction) {
  DemSettings s;
  s.gravity = Vec3::Zero();
  s.restitution = restitution;
  s.wall_restitution = restitution;
  s.tangential = tangential;
  s.friction = friction;
  s.walls.friction.fill(friction);
  s.walls.lo = Vec3::Zero();
  s.walls.hi = Vec3(0.05, 0.05, 0.05);
  return s;
}

// Steps of t_c / steps_per_contact for the pair (m_eff = m/2) or the wall (m_eff = m).
inline void resolve_contact_in(DemSettings& s, double effective_mass, int steps_per_contact) {
  s.time_step = collision_time(s.normal_stiffness, effective_mass, damping_ratio(s.restitution)) / steps_per_contact;
}

struct ContactRecord {
  long contact_steps = 0;  // force evaluations that saw the contact
};

// Runs step by step until the contact has been seen and is open again; after_step(engine) sees each
// step's forces (Particles::force holds the last step's contact forces).
template <class AfterStep>
ContactRecord run_through_contact(Engine& engine, AfterStep after_step, long max_steps = 1000000) {
  ContactRecord rec;
  bool seen = false;
  for (long s = 0; s < max_steps; ++s) {
    engine.run(1);
    after_step(engine);
    const bool touching = engine.pair_contacts() + engine.wall_contacts() > 0;
    if (touching) {
      seen = true;
      ++rec.contact_steps;
    } else if (seen) {
      return rec;
    }
  }
  return rec;
}

inline ContactRecord run_through_contact(Engine& engine) {
  return run_through_contact(engine, [](const Engine&) {});
}

}  // namespace cfddem::dem::testing
