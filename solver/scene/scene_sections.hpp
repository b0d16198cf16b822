#pragma once
// One reader per scene section; each reads its keys from the JsonObject and rejects the rest.
#include <string_view>
#include <utility>

#include "solver/core/json_object.hpp"
#include "solver/scene/scene.hpp"

namespace cfddem::scene {

// The scene's names for the gas module's pressure solvers (one table for reading and writing).
inline constexpr std::pair<const char*, gas::PressureSolverKind> kPressureSolvers[] = {
    {"simplicial_ldlt", gas::PressureSolverKind::simplicial_ldlt},
    {"conjugate_gradient_ic", gas::PressureSolverKind::conjugate_gradient_ic},
    {"conjugate_gradient_diagonal", gas::PressureSolverKind::conjugate_gradient_diagonal}};

inline std::string_view pressure_solver_name(gas::PressureSolverKind kind) {
  for (const auto& [name, k] : kPressureSolvers)
    if (k == kind) return name;
  return "?";
}

}  // namespace cfddem::scene

namespace cfddem::scene::sections {

void read_domain(core::JsonObject& o, Scene& s);
void read_grid(core::JsonObject& o, Scene& s);
void read_gas(core::JsonObject& o, Scene& s);
void read_particles(core::JsonObject& o, const std::filesystem::path& folder, Scene& s);
void read_contact(core::JsonObject& o, Scene& s);
void read_coupling(core::JsonObject& o, Scene& s);
void read_void_fraction(core::JsonObject& o, Scene& s);
void read_probes(core::JsonObject& o, Scene& s);
void read_output(core::JsonObject& o, Scene& s);

}  // namespace cfddem::scene::sections
