#pragma once
// Granular temperature, the kinetic energy of the particles' velocity fluctuations:
// Theta = <|v - v_mean|^2> / 3 (m^2/s^2), per cell about the cell's mean velocity, as the
// seed's Table 3 reports its maximum (0.0994 m^2/s^2 at 0.9 m/s).
#include <vector>

#include "solver/core/types.hpp"
#include "solver/grid/structured_grid.hpp"

namespace cfddem::probes {

struct GranularTemperature {
  std::vector<core::Real> per_cell;  // 0 where a cell holds fewer than two particles
  core::Real maximum;
  core::Real bed_average;  // particle-weighted mean over the cells with two or more particles
};

// Particles are binned by their centres.
GranularTemperature granular_temperature(const grid::StructuredGrid& grid, const std::vector<core::Vec3>& positions,
                                         const std::vector<core::Vec3>& velocities);

}  // namespace cfddem::probes
