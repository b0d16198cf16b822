#include "solver/coupling/coupling_settings.hpp"

#include <cmath>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::coupling {

void validate(const CouplingSettings& s, Real dem_time_step) {
  if (!(s.fluid_time_step > 0) || !std::isfinite(s.fluid_time_step)) {
    throw core::InputError("coupling.fluid_time_step", fmt::format("{}", s.fluid_time_step), "must be positive");
  }
  if (s.dem_substeps < 1) {
    throw core::InputError("coupling.dem_substeps", std::to_string(s.dem_substeps), "must be at least 1");
  }
  if (std::abs(s.dem_substeps * dem_time_step / s.fluid_time_step - 1.0) > 1e-9) {
    throw core::InputError("coupling.dem_substeps", std::to_string(s.dem_substeps),
                           fmt::format("times the DEM step {} s must equal the fluid step {} s", dem_time_step,
                                       s.fluid_time_step));
  }
}

}  // namespace cfddem::coupling
