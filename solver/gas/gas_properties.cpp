#include "solver/gas/gas_properties.hpp"

#include <fmt/format.h>

#include <cmath>

#include "solver/core/input_error.hpp"

namespace cfddem::gas {

void validate(const GasProperties& p) {
  if (!(std::isfinite(p.density) && p.density > 0))
    throw core::InputError("gas.density", fmt::format("{}", p.density), "must be a finite density > 0 kg/m3");
  if (!(std::isfinite(p.viscosity) && p.viscosity > 0))
    throw core::InputError("gas.viscosity", fmt::format("{}", p.viscosity),
                           "must be a finite dynamic viscosity > 0 Pa s");
  if (!p.gravity.allFinite())
    throw core::InputError("gas.gravity", fmt::format("{} {} {}", p.gravity[0], p.gravity[1], p.gravity[2]),
                           "must be finite");
}

}  // namespace cfddem::gas
