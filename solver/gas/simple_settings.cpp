#include "solver/gas/simple_settings.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "solver/core/input_error.hpp"

namespace cfddem::gas {

namespace {
void require(bool ok, const char* field, Real value, const char* rule) {
  if (!ok) throw core::InputError(std::string("gas.simple.") + field, fmt::format("{}", value), rule);
}
}  // namespace

void validate(const SimpleSettings& s) {
  require(std::isfinite(s.residual_tolerance) && s.residual_tolerance > 0 && s.residual_tolerance < 1,
          "residual_tolerance", s.residual_tolerance, "must lie in (0, 1)");
  require(s.max_iterations >= 1, "max_iterations", s.max_iterations, "must be >= 1");
  require(s.max_steady_iterations >= 1, "max_steady_iterations", s.max_steady_iterations, "must be >= 1");
  require(s.velocity_relaxation > 0 && s.velocity_relaxation <= 1, "velocity_relaxation", s.velocity_relaxation,
          "must lie in (0, 1]");
  require(s.pressure_relaxation > 0 && s.pressure_relaxation <= 1, "pressure_relaxation", s.pressure_relaxation,
          "must lie in (0, 1]");
  require(s.momentum_solver_tolerance > 0 && s.momentum_solver_tolerance < 1, "momentum_solver_tolerance",
          s.momentum_solver_tolerance, "must lie in (0, 1)");
  require(s.pressure_solver_tolerance > 0 && s.pressure_solver_tolerance < 1, "pressure_solver_tolerance",
          s.pressure_solver_tolerance, "must lie in (0, 1)");
  require(s.intermediate_pressure_tolerance >= s.pressure_solver_tolerance && s.intermediate_pressure_tolerance < 1,
          "intermediate_pressure_tolerance", s.intermediate_pressure_tolerance,
          "must lie in [pressure_solver_tolerance, 1)");
  require(std::isfinite(s.courant_limit) && s.courant_limit > 0, "courant_limit", s.courant_limit,
          "must be finite and > 0");
  require(std::isfinite(s.velocity_limit) && s.velocity_limit > 0, "velocity_limit", s.velocity_limit,
          "must be finite and > 0");
}

}  // namespace cfddem::gas
