#pragma once
// Forces of the gas on each particle for the next DEM sub-steps (solver/README.md section 3):
// drag f_d = V beta/(1 - eps) (u - v) and the pressure-gradient force -V grad p, with u, eps
// and grad p interpolated at the particle centre. Semi-implicit: the coefficient
// c = V beta/(1 - eps) goes to the DEM's implicit slot (seed Eq. 13); explicit: c (u - v) is
// frozen into the explicit force.
#include <vector>

#include "solver/coupling/coupling_settings.hpp"
#include "solver/coupling/gas_at_cells.hpp"
#include "solver/dem/external_forces.hpp"
#include "solver/dem/particles.hpp"
#include "solver/gas/gas_properties.hpp"
#include "solver/grid/structured_grid.hpp"

namespace cfddem::coupling {

// Per-particle gas state at the centres, kept between calls (no allocation per step).
struct ParticleGasState {
  std::vector<core::Vec3> gas_velocity;
  std::vector<core::Vec3> pressure_gradient;
  std::vector<core::Real> void_fraction;
  std::vector<core::Real> drag_coefficient;  // c = V beta/(1 - eps), kg/s
};

// Interpolates the gas at every particle and evaluates the drag law (dispatched once).
void sample_gas(const CouplingSettings& settings, const gas::GasProperties& gas, const grid::StructuredGrid& grid,
                const GasAtCells& cells, const std::vector<core::Real>& eps, const dem::Particles& particles,
                ParticleGasState& out);

// Writes the DEM's external forces from the sampled state.
void set_fluid_forces(const CouplingSettings& settings, const dem::Particles& particles, const ParticleGasState& state,
                      dem::ExternalForces& out);

}  // namespace cfddem::coupling
