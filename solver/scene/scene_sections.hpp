#pragma once
// One reader per scene section; each reads its keys from the JsonObject and rejects the rest.
#include <string_view>
#include <utility>

#include "solver/core/json_object.hpp"
#include "solver/scene/scene.hpp"

namespace cfddem::scene {

inline std::string_view pressure_solver_name(gas::PressureSolverKind kind) {
  return core::name_of_choice(gas::kPressureSolvers, kind);
}

}  // namespace cfddem::scene

namespace cfddem::scene::sections {

// The scene's gas boundaries: inlet (through its window, if any) below, outlet at
// `outlet_pressure` on top, its choice of slip or no-slip side and front/back walls.
gas::BoundarySet fluidised_bed_boundaries(const Scene& s, double outlet_pressure);

void read_domain(core::JsonObject& o, Scene& s);
void read_grid(core::JsonObject& o, Scene& s);
void read_gas(core::JsonObject& o, Scene& s);
void read_particles(core::JsonObject& o, const std::filesystem::path& folder, Scene& s);
void read_contact(core::JsonObject& o, Scene& s);
void read_neighbour_list(core::JsonObject& o, Scene& s);
void read_coupling(core::JsonObject& o, Scene& s);
void read_void_fraction(core::JsonObject& o, Scene& s);
void read_probes(core::JsonObject& o, Scene& s);
void read_output(core::JsonObject& o, Scene& s);

}  // namespace cfddem::scene::sections
