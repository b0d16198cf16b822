#pragma once
// Tangential contact models, one small type each; the engine picks one per run and instantiates its
// loop for it, so a model that is off costs no arithmetic and no storage (solver/README.md section 9).
// Each returns the tangential force on particle i given the tangential contact velocity v_t of i
// relative to its partner, the compressive normal force F_n >= 0 (normal_force.hpp), the pair's
// dashpot gamma (the tangential dashpot equals the normal one, as in LIGGGHTS' hooke model) and the
// friction coefficient mu.
#include <cmath>

#include "solver/core/types.hpp"

namespace cfddem::dem {

using core::Real;
using core::Vec3;

// Frictionless contacts: no tangential force, no torque, nothing rotates.
struct NoTangentialForce {
  static constexpr bool active = false;
  static constexpr bool history = false;
};

// Viscous tangential force capped by Coulomb, no memory ("tangential no_history" in LIGGGHTS):
// F_t = -min(gamma |v_t|, mu F_n) v_t / |v_t|.
struct ViscousCoulombFriction {
  static constexpr bool active = true;
  static constexpr bool history = false;

  Vec3 force(const Vec3& v_t, Real normal_force, Real gamma, Real mu) const {
    Vec3 f = -gamma * v_t;
    const Real limit = mu * normal_force;
    const Real f2 = f.squaredNorm();
    if (f2 > limit * limit) f *= limit / std::sqrt(f2);
    return f;
  }
};

// Cundall-Strack (1979) tangential spring with Coulomb limit. The spring xi is the tangential
// displacement accumulated since first touch, kept per contact (pair history, wall history):
// it follows the contact normal (projected onto the current tangent plane each step, as LAMMPS'
// and LIGGGHTS' hooke/history do; the length lost is second order in the turn per step), grows by v_t dt, and when |k_t xi + gamma v_t| exceeds mu F_n the contact slides and xi is cut
// back to the length that the Coulomb force implies. The engine starts xi from zero whenever
// a contact closes anew. k_t = ratio * k_n; 2/7 makes the tangential and normal oscillations of a
// sphere on a wall equally long (the usual choice, solver/README.md section 3).
struct CundallStrackFriction {
  static constexpr bool active = true;
  static constexpr bool history = true;
  Real stiffness;  // k_t (N/m)

  Vec3 force(const Vec3& n, const Vec3& v_t, Real normal_force, Real gamma, Real mu, Real dt, Vec3& spring) const {
    spring -= spring.dot(n) * n;
    spring += v_t * dt;
    Vec3 f = -stiffness * spring - gamma * v_t;
    const Real limit = mu * normal_force;
    const Real f2 = f.squaredNorm();
    if (f2 > limit * limit) {
      f *= limit / std::sqrt(f2);
      spring = -(f + gamma * v_t) / stiffness;
    }
    return f;
  }
};

}  // namespace cfddem::dem
