#pragma once
// Linear spring-dashpot contact (Cundall & Strack 1979): F_n = k_n delta + gamma d(delta)/dt with the
// dashpot set from the restitution coefficient e and the pair's effective mass m_eff, so that the
// closed-form damped oscillator rebounds with exactly e:
//   zeta = -ln e / sqrt(pi^2 + ln^2 e),  gamma = 2 zeta sqrt(k_n m_eff),
//   contact duration t_c = pi / (sqrt(k_n / m_eff) sqrt(1 - zeta^2)).
// m_eff = m_i m_j / (m_i + m_j) for a pair, m_i for a wall (seed Table 2: k_n 1e4 N/m, e 0.9).
#include "solver/core/types.hpp"

namespace cfddem::dem {

using core::Real;
using core::Vec3;

// Damping ratio that makes the linear spring-dashpot rebound with restitution e (0 < e <= 1).
Real damping_ratio(Real restitution);

// Dashpot coefficient gamma (kg/s) for stiffness k_n, effective mass m_eff and damping ratio zeta.
Real dashpot_coefficient(Real normal_stiffness, Real effective_mass, Real zeta);

// Duration of a linear spring-dashpot contact (from first touch until the overlap is zero again).
Real collision_time(Real normal_stiffness, Real effective_mass, Real zeta);

// Rebound speed ratio of the closed form, exp(-zeta pi / sqrt(1 - zeta^2)); the inverse of damping_ratio.
Real restitution_of(Real zeta);

inline Real effective_mass(Real m_i, Real m_j) { return m_i * m_j / (m_i + m_j); }

}  // namespace cfddem::dem
