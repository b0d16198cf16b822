#pragma once
// Figures of a packed bed, measured the way the LIGGGHTS anchor does (reports/generated/dem/liggghts/):
// height h = 2 z_cm above the floor (exact for a uniform bed), solid fraction
// phi = N V_p / (L_x L_y h), the highest centre, kinetic energy and contacts per particle.
#include "solver/dem/dem_engine.hpp"

namespace cfddem::dem {

struct BedStatistics {
  long particles = 0;
  Real height = 0.0;           // 2 (z_cm - z_floor), m
  Real solid_fraction = 0.0;
  Real highest_centre = 0.0;   // above the floor, m
  Real kinetic_energy = 0.0;   // J, translational + rotational
  Real contacts_per_particle = 0.0;  // particle-particle contacts (r < r_i + r_j), walls not counted
};

BedStatistics bed_statistics(const Engine& engine);

}  // namespace cfddem::dem
