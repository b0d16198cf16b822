#pragma once
// Constant-density gas (solver/README.md section 1: air at 1.125 kg/m3, 1.8e-5 Pa s in the reference bed).
#include "solver/core/types.hpp"

namespace cfddem::gas {

using core::Real;
using core::Vec3;

struct GasProperties {
  Real density = 1.125;     // kg/m3
  Real viscosity = 1.8e-5;  // Pa s
  Vec3 gravity{0.0, 0.0, -9.81};
};

// Throws core::InputError naming "gas.density", "gas.viscosity" or "gas.gravity" for a
// non-positive or non-finite density or viscosity, or a non-finite gravity.
void validate(const GasProperties& properties);

}  // namespace cfddem::gas
