#include <fmt/format.h>

#include "solver/gas/residual_norm.hpp"
#include "solver/scene/scene.hpp"
#include "solver/scene/scene_sections.hpp"

namespace cfddem::scene {

using nlohmann::json;

namespace {

json vec(const Vec3& v) { return json::array({v[0], v[1], v[2]}); }

json initial_json(const InitialBed& b) {
  if (!b.pour) return {{"bed_file", b.bed_file.string()}};
  const auto& p = *b.pour;
  return {{"pour", {{"count", p.count}, {"seed", p.seed}, {"fill_height", p.fill_height}, {"spacing", p.spacing}}}};
}

json lines_json(const std::vector<Probes::Line>& lines) {
  json out = json::array();
  for (const auto& l : lines)
    out.push_back({{"name", l.name}, {"from", vec(l.from)}, {"to", vec(l.to)}, {"points", l.points}, {"series", l.series}});
  return out;
}

json planes_json(const std::vector<Probes::Plane>& planes) {
  json out = json::array();
  for (const auto& p : planes)
    out.push_back({{"name", p.name}, {"origin", vec(p.origin)}, {"u_end", vec(p.u_end)}, {"v_end", vec(p.v_end)},
                   {"points", p.points}});
  return out;
}

}  // namespace

json resolved_scene(const Scene& s) {
  const auto& c = s.coupling;
  json voidage = json::array();
  for (const auto& p : s.probes.voidage_points) voidage.push_back(vec(p));
  json clamp = c.clamp.active() ? json(c.clamp.minimum) : json(nullptr);
  json out = {
      {"name", s.name},
      {"domain", {{"size", vec(s.domain)}}},
      {"grid", {{"cells", s.cells}}},
      {"gravity", vec(s.gravity)},
      {"gas",
       {{"density", s.gas.density},
        {"viscosity", s.gas.viscosity},
        {"inlet_velocity", s.inlet_velocity},
        {"inlet_ramp", s.inlet_ramp},
        {"front_back_walls", s.slip_front_back ? "slip" : "no_slip"},
        {"side_walls", s.slip_side_walls ? "slip" : "no_slip"},
        {"outlet_pressure", s.boundaries.top().pressure},
        {"convection", std::string(core::name_of_alternative(s.convection))},
        {"simple",
         {{"residual_tolerance", s.simple.residual_tolerance},
          {"residual_norm", gas::kResidualNorm},
          {"max_iterations", s.simple.max_iterations},
          {"algorithm", core::name_of_choice(gas::kPressureVelocityCouplings, s.simple.algorithm)},
          {"velocity_relaxation", s.simple.velocity_relaxation},
          {"pressure_relaxation", s.simple.pressure_relaxation},
          {"pressure_solver", std::string(pressure_solver_name(s.simple.pressure_solver))},
          {"courant_limit", s.simple.courant_limit},
          {"intermediate_pressure_tolerance", s.simple.intermediate_pressure_tolerance}}}}},
      {"particles", {{"diameter", s.particle_diameter}, {"density", s.particle_density}, {"initial", initial_json(s.initial)}}},
      {"contact",
       {{"normal_stiffness", s.dem.normal_stiffness},
        {"restitution", s.dem.restitution},
        {"wall_restitution", s.dem.wall_restitution},
        {"friction", s.dem.friction},
        {"wall_friction", s.dem.walls.friction[0]},
        {"tangential", core::name_of_choice(dem::kTangentialModels, s.dem.tangential)},
        {"tangential_stiffness_ratio", s.dem.tangential_stiffness_ratio},
        {"rolling_friction", s.dem.rolling_friction}}},
      {"neighbour_list",
       {{"skin", s.dem.skin}, {"near_skin", s.dem.near_skin}, {"sort_every_builds", s.dem.sort_every_builds}}},
      {"coupling",
       {{"fluid_time_step", c.fluid_time_step},
        {"dem_substeps", c.dem_substeps},
        {"drag_law", std::string(drag::name_of(c.drag_law))},
        {"drag_coupling", core::name_of_choice(coupling::kDragCouplings, c.drag_coupling)},
        {"interpolation", std::string(core::name_of_alternative(c.interpolation))},
        {"pressure_gradient_force", c.pressure_gradient_force}}},
      {"void_fraction", {{"method", void_fraction::method_name(c.void_fraction)}, {"clamp", clamp}}},
      {"time", {{"duration", s.duration}}},
      {"statistics", {{"window", s.statistics_window}}},
      {"probes",
       {{"pressure_heights", s.probes.pressure_heights},
        {"voidage_points", voidage},
        {"bed_height_quantile", s.probes.bed_height_quantile},
        {"tracked_particle", s.probes.tracked_particle ? json(*s.probes.tracked_particle) : json(nullptr)},
        {"lines", lines_json(s.probes.lines)},
        {"planes", planes_json(s.probes.planes)}}},
      {"output",
       {{"series_every", s.output.series_every},
        {"vtk_every", s.output.vtk_every},
        {"checkpoint_every", s.output.checkpoint_every},
        {"field_averages", s.output.field_averages}}},
  };
  if (const auto& w = s.inlet_window)
    out["gas"]["inlet_window"] = {{"x", {w->lo[0], w->hi[0]}}, {"y", {w->lo[1], w->hi[1]}}};
  return out;
}

}  // namespace cfddem::scene
