#pragma once
// Checks a DEM scene before anything runs; throws core::InputError naming the field, the value and
// the rule: non-positive or non-finite properties, a time step above max_step_fraction of the
// shortest collision time (the message gives the ratio, the collision time and the largest allowed
// step), particles whose centre is outside the box, initial overlaps (pair or wall) beyond
// overlap_tolerance of the smaller radius. Returns the shortest collision time (s).
#include "solver/dem/dem_settings.hpp"
#include "solver/dem/particles.hpp"

namespace cfddem::dem {

Real validate_dem_input(const Particles& particles, const DemSettings& settings);

}  // namespace cfddem::dem
