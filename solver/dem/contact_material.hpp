#pragma once
// Linear spring-dashpot contact (Cundall & Strack 1979): F_n = k_n delta + gamma d(delta)/dt with the
// dashpot set from the restitution coefficient e and the pair's effective mass m_eff, so that the
// closed-form damped oscillator rebounds with exactly e:
//   zeta = -ln e / sqrt(pi^2 + ln^2 e),  gamma = 2 zeta sqrt(k_n m_eff),
//   contact duration t_c = pi / (sqrt(k_n / m_eff) sqrt(1 - zeta^2)).
// m_eff = m_i m_j / (m_i + m_j) for a pair, m_i for a wall (seed Table 2: k_n 1e4 N/m, e 0.9).
// This is how LIGGGHTS and LAMMPS set the dashpot too. The engine cuts the force at zero
// (normal_force.hpp), which ends the push before the overlap closes; the rebound that law really
// gives is clipped_restitution below (Schwager & Poeschel, Granular Matter 9 (2007) 465), derived
// from the same oscillator, delta = (v0/omega) e^(-beta t) sin(omega t) with beta = zeta omega_0 and
// omega = omega_0 sqrt(1 - zeta^2): the force m (omega_0^2 delta + 2 beta delta') first vanishes at
// omega t_f = theta = atan2(2 zeta sqrt(1 - zeta^2), 2 zeta^2 - 1), where delta' = -v0 e^(-beta t_f),
// so e_clipped = exp(-zeta theta / sqrt(1 - zeta^2)); the spheres then part at constant speed from
// the overlap delta(t_f) = 2 beta v0 e^(-beta t_f) / omega_0^2, which takes 2 zeta / omega_0 more.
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

// Rebound speed ratio of the force-clipped law (see above); above restitution_of(zeta) for zeta > 0.
Real clipped_restitution(Real zeta);

// Duration of a force-clipped contact, first touch until the overlap is zero again:
// theta / (omega_0 sqrt(1 - zeta^2)) + 2 zeta / omega_0.
Real clipped_contact_duration(Real normal_stiffness, Real effective_mass, Real zeta);

inline Real effective_mass(Real m_i, Real m_j) { return m_i * m_j / (m_i + m_j); }

}  // namespace cfddem::dem
